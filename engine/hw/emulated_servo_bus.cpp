#include "engine/hw/emulated_servo_bus.h"

namespace dyret::hw {

EmulatedServoBus::EmulatedServoBus(const std::vector<const mx::ModelTable*>& tables) {
  for (std::size_t i = 0; i < tables.size(); ++i)
    servos_.emplace_back(*tables[i], std::uint8_t(i));
}

EmulatedServo* EmulatedServoBus::byId(std::uint8_t id) {
  for (EmulatedServo& s : servos_) {
    if (s.id() == id)
      return &s;
  }
  return nullptr;
}

bool EmulatedServoBus::allTorqueOn() const {
  for (const EmulatedServo& s : servos_) {
    if (!s.torqueOn())
      return false;
  }
  return true;
}

void EmulatedServoBus::reply(Outcome& out, const EmulatedServo& servo, std::uint8_t error,
                             const Bytes& data) {
  const std::uint8_t err = std::uint8_t(error | (servo.alert() ? dxl::kAlertBit : 0));
  const Bytes packet = dxl::encodeStatus(servo.id(), err, data);
  out.replies.insert(out.replies.end(), packet.begin(), packet.end());
}

void EmulatedServoBus::write(Outcome& out, EmulatedServo& servo, std::uint16_t address,
                             const Bytes& data, bool answer) {
  const std::uint8_t error = servo.write(address, data);
  if (error == EmulatedServo::kOk) {
    out.settings_changed = true;
    // DyRET's host switches the servos on in ID order: the last one's write completes it.
    torque_switched_on_ = torque_switched_on_ || (address == mx::kTorqueEnable &&
                                                  servo.torqueOn() && &servo == &servos_.back());
    out.goal_position_written = out.goal_position_written ||
                                (address <= mx::kGoalPosition &&
                                 address + data.size() >= mx::kGoalPosition + 4u);
  }
  if (answer)
    reply(out, servo, error, {});
}

EmulatedServoBus::Outcome EmulatedServoBus::handle(const dxl::Packet& p) {
  Outcome out;
  torque_switched_on_ = false;
  const bool broadcast = p.id == dxl::kBroadcastId;
  const auto& par = p.parameters;
  EmulatedServo* target = broadcast ? nullptr : byId(p.id);
  if (!broadcast && !target)
    return out;  // nobody with that ID on this bus: silence
  switch (p.instruction) {
    case dxl::kPing:
      // Every level answers a ping; a broadcast ping makes each servo answer, by ID.
      for (EmulatedServo& s : servos_) {
        if (broadcast || &s == target) {
          const std::uint16_t model = s.modelNumber();
          reply(out, s, 0, {std::uint8_t(model & 0xFF), std::uint8_t(model >> 8),
                            s.firmwareVersion()});
        }
      }
      break;
    case dxl::kRead: {
      if (broadcast)
        break;  // a broadcast read is not answered
      if (par.size() != 4) {
        if (target->statusReturnLevel() >= 1)
          reply(out, *target, EmulatedServo::kDataLengthError, {});
        break;
      }
      Bytes data;
      const std::uint8_t error = target->read(le16(&par[0]), le16(&par[2]), data);
      if (target->statusReturnLevel() >= 1)
        reply(out, *target, error, error == EmulatedServo::kOk ? data : Bytes{});
      break;
    }
    case dxl::kWrite: {
      const bool valid = par.size() >= 3;
      for (EmulatedServo& s : servos_) {
        if (!(broadcast || &s == target))
          continue;
        const bool answer = !broadcast && s.statusReturnLevel() >= 2;
        if (!valid) {
          if (answer)
            reply(out, s, EmulatedServo::kDataLengthError, {});
          continue;
        }
        write(out, s, le16(&par[0]), Bytes(par.begin() + 2, par.end()), answer);
      }
      break;
    }
    case dxl::kReboot:
      for (EmulatedServo& s : servos_) {
        if (!(broadcast || &s == target))
          continue;
        // The status goes out under the old level, before the servo restarts.
        if (!broadcast && s.statusReturnLevel() >= 2)
          reply(out, s, 0, {});
        s.reboot();
        out.settings_changed = true;
      }
      break;
    case dxl::kSyncWrite: {
      // ADDR(2) LEN(2) then ID + LEN data bytes per servo, any IDs in any order; no replies.
      if (!broadcast || par.size() < 4)
        break;
      const std::uint16_t address = le16(&par[0]);
      const std::uint16_t length = le16(&par[2]);
      if (length == 0)
        break;
      for (std::size_t o = 4; o + 1 + length <= par.size(); o += 1 + length) {
        if (EmulatedServo* s = byId(par[o]))
          write(out, *s, address, Bytes(par.begin() + long(o) + 1, par.begin() + long(o) + 1 + length),
                false);
      }
      break;
    }
    case dxl::kBulkWrite: {
      // Per servo: ID, ADDR(2), LEN(2), data.
      if (!broadcast)
        break;
      for (std::size_t o = 0; o + 5 <= par.size();) {
        const std::uint16_t length = le16(&par[o + 3]);
        if (o + 5 + length > par.size())
          break;
        if (EmulatedServo* s = byId(par[o]))
          write(out, *s, le16(&par[o + 1]),
                Bytes(par.begin() + long(o) + 5, par.begin() + long(o) + 5 + length), false);
        o += 5 + length;
      }
      break;
    }
    case dxl::kSyncRead: {
      // ADDR(2) LEN(2) then the IDs; each answers in the order listed.
      if (!broadcast || par.size() < 4)
        break;
      const std::uint16_t address = le16(&par[0]);
      const std::uint16_t length = le16(&par[2]);
      for (std::size_t o = 4; o < par.size(); ++o) {
        EmulatedServo* s = byId(par[o]);
        if (!s || s->statusReturnLevel() < 1)
          continue;
        Bytes data;
        const std::uint8_t error = s->read(address, length, data);
        reply(out, *s, error, error == EmulatedServo::kOk ? data : Bytes{});
      }
      break;
    }
    case dxl::kBulkRead: {
      // Per servo: ID, ADDR(2), LEN(2); each answers in the order listed.
      if (!broadcast)
        break;
      for (std::size_t o = 0; o + 5 <= par.size(); o += 5) {
        EmulatedServo* s = byId(par[o]);
        if (!s || s->statusReturnLevel() < 1)
          continue;
        Bytes data;
        const std::uint8_t error = s->read(le16(&par[o + 1]), le16(&par[o + 3]), data);
        reply(out, *s, error, error == EmulatedServo::kOk ? data : Bytes{});
      }
      break;
    }
    default:
      // Reg Write, Action, Factory Reset, Clear and the rest are not emulated.
      if (!broadcast && target->statusReturnLevel() >= 2)
        reply(out, *target, EmulatedServo::kInstructionError, {});
  }
  out.torque_on_for_all = torque_switched_on_ && allTorqueOn();
  return out;
}

}  // namespace dyret::hw
