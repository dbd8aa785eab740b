#include "engine/hw/servo_bus.h"

#include <chrono>

#include "engine/core/error.h"
#include "engine/model/dyret_servo_gains.h"

namespace dyret::hw {

namespace {

std::vector<std::uint8_t> allIds() {
  std::vector<std::uint8_t> ids;
  for (int i = 0; i < ServoBus::kServos; ++i) {
    ids.push_back(std::uint8_t(i));
  }
  return ids;
}

}  // namespace

ServoBus::ServoBus(ByteLink& link, Options options) : link_(link), options_(options) {}

std::vector<dxl::Packet> ServoBus::exchange(const Bytes& packet,
                                            const std::vector<std::uint8_t>& ids,
                                            const char* what) {
  using Clock = std::chrono::steady_clock;
  std::string problem;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    link_.discardInput();
    parser_.clear();
    link_.write(packet);
    std::vector<dxl::Packet> replies;
    const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
    Bytes incoming;
    while (replies.size() < ids.size()) {
      while (auto p = parser_.next()) {
        // Replies come in the order the IDs were listed; anything else is stale.
        if (p->instruction == dxl::kStatus && p->id == ids[replies.size()]) {
          replies.push_back(std::move(*p));
          if (replies.size() == ids.size())
            break;
        }
      }
      if (replies.size() == ids.size())
        break;
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0)
        break;
      incoming.clear();
      link_.read(incoming, int(left));
      parser_.feed(incoming);
    }
    if (replies.size() == ids.size()) {
      return replies;
    }
    problem = "no reply from servo " + std::to_string(ids[replies.size()]) + " within " +
              std::to_string(options_.reply_timeout_ms) + " ms";
  }
  throw HardwareError(link_.description() + ": " + what + ": " + problem + " (" +
                      std::to_string(options_.retries + 1) + " tries)");
}

std::uint16_t ServoBus::ping(std::uint8_t id) {
  const auto replies = exchange(dxl::ping(id), {id}, "ping");
  if (replies[0].parameters.size() != 3) {
    throw HardwareError(link_.description() + ": ping: servo " + std::to_string(id) +
                        " sent a malformed reply");
  }
  return le16(replies[0].parameters.data());
}

void ServoBus::setTorque(bool on) {
  for (std::uint8_t id : allIds()) {
    link_.write(dxl::write(id, mx::kTorqueEnable, {std::uint8_t(on ? 1 : 0)}));
  }
}

void ServoBus::setStatusReturnLevel(std::uint8_t level) {
  for (std::uint8_t id : allIds()) {
    link_.write(dxl::write(id, mx::kStatusReturnLevel, {level}));
  }
}

void ServoBus::writePositionGains() {
  for (std::uint8_t id : allIds()) {
    const PositionGains gains = gainsForJoint(id % 3);
    for (const auto& [address, value] : {std::pair{mx::kPositionPGain, gains.p},
                                        std::pair{mx::kPositionIGain, gains.i},
                                        std::pair{mx::kPositionDGain, gains.d}}) {
      Bytes data;
      putLe16(data, value);
      link_.write(dxl::write(id, address, data));
    }
  }
}

void ServoBus::setProfileVelocity(std::uint32_t value) {
  std::vector<Bytes> data;
  for (int i = 0; i < kServos; ++i) {
    Bytes d;
    putLe32(d, value);
    data.push_back(d);
  }
  link_.write(dxl::syncWrite(mx::kProfileVelocity, allIds(), data));
}

void ServoBus::writeGoals(const std::array<std::int32_t, kServos>& raw) {
  std::vector<Bytes> data;
  for (std::int32_t r : raw) {
    Bytes d;
    putLe32(d, std::uint32_t(r));
    data.push_back(d);
  }
  link_.write(dxl::syncWrite(mx::kGoalPosition, allIds(), data));
}

void ServoBus::readStates(std::array<mx::ServoState, kServos>& states,
                          std::array<std::uint8_t, kServos>& errors) {
  const auto replies =
      exchange(dxl::syncRead(mx::kStateBlockAddress, mx::kStateBlockLength, allIds()), allIds(),
               "sync read");
  for (int i = 0; i < kServos; ++i) {
    errors[std::size_t(i)] = replies[std::size_t(i)].error;
    if (!mx::decodeStateBlock(replies[std::size_t(i)].parameters, states[std::size_t(i)])) {
      throw HardwareError(link_.description() + ": sync read: servo " + std::to_string(i) +
                          " sent " + std::to_string(replies[std::size_t(i)].parameters.size()) +
                          " bytes instead of 23 (" + dxl::errorName(errors[std::size_t(i)]) + ")");
    }
  }
}

std::uint8_t ServoBus::readHardwareError(std::uint8_t id) {
  const auto replies = exchange(dxl::read(id, mx::kHardwareErrorStatus, 1), {id}, "read");
  if (replies[0].parameters.size() != 1) {
    throw HardwareError(link_.description() + ": hardware error status of servo " +
                        std::to_string(id) + ": malformed reply");
  }
  return replies[0].parameters[0];
}

std::array<std::uint8_t, ServoBus::kServos> ServoBus::readHardwareErrors() {
  const auto replies = exchange(dxl::syncRead(mx::kHardwareErrorStatus, 1, allIds()), allIds(),
                                "sync read of the hardware error status");
  std::array<std::uint8_t, kServos> errors{};
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (replies[i].parameters.size() != 1) {
      throw HardwareError(link_.description() + ": hardware error status of servo " +
                          std::to_string(i) + ": malformed reply");
    }
    errors[i] = replies[i].parameters[0];
  }
  return errors;
}

void ServoBus::reboot(std::uint8_t id) {
  link_.write(dxl::reboot(id));
}

}  // namespace dyret::hw
