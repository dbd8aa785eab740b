#include "engine/hw/emulated_servo.h"

#include <algorithm>

namespace dyret::hw {

namespace {

bool validOperatingMode(std::int64_t mode) {
  // Current, velocity, position, extended position, current-based position, PWM.
  return mode == 0 || mode == 1 || mode == 3 || mode == 4 || mode == 5 || mode == 16;
}

std::int64_t decode(const std::uint8_t* bytes, std::uint8_t size, bool is_signed) {
  std::uint64_t v = 0;
  for (int i = size - 1; i >= 0; --i)
    v = (v << 8) | bytes[i];
  if (is_signed && size < 8 && (v >> (8 * size - 1)) & 1U)
    v |= ~std::uint64_t(0) << (8 * size);
  return std::int64_t(v);
}

}  // namespace

EmulatedServo::EmulatedServo(const mx::ModelTable& table, std::uint8_t id)
    : table_(&table), memory_(table.size, 0) {
  setInitial(mx::Area::kEeprom);
  setInitial(mx::Area::kRam);
  store(mx::kId, 1, id);
  store(mx::kBaudRate, 1, mx::kBaud1Mbps);
}

void EmulatedServo::setInitial(mx::Area area) {
  for (const mx::Item& item : table_->items) {
    if (item.area == area)
      store(item.address, item.size, item.initial);
  }
}

void EmulatedServo::store(std::uint16_t address, std::uint8_t size, std::int64_t value) {
  for (std::uint8_t i = 0; i < size; ++i)
    memory_[address + i] = std::uint8_t(std::uint64_t(value) >> (8 * i));
}

std::int64_t EmulatedServo::valueAt(std::uint16_t address, std::uint8_t size) const {
  const mx::Item* item = mx::itemHolding(*table_, address);
  return decode(&memory_[address], size, item && item->is_signed);
}

std::uint16_t EmulatedServo::resolve(std::uint16_t address) const {
  const int n = mx::indirectDataIndex(address);
  if (n == 0)
    return address;
  const std::uint16_t target = std::uint16_t(valueAt(mx::indirectAddressOf(n), 2));
  return target < memory_.size() ? target : address;
}

std::uint8_t EmulatedServo::read(std::uint16_t address, std::uint16_t length, Bytes& out) const {
  if (length == 0 || std::size_t(address) + length > memory_.size())
    return kAccessError;
  out.clear();
  for (std::uint16_t i = 0; i < length; ++i)
    out.push_back(memory_[resolve(std::uint16_t(address + i))]);  // gaps read as 0
  return kOk;
}

std::uint8_t EmulatedServo::checkWrite(std::uint16_t address, const Bytes& data) const {
  if (data.empty() || std::size_t(address) + data.size() > memory_.size())
    return kAccessError;
  for (std::size_t i = 0; i < data.size();) {
    const std::uint16_t at = resolve(std::uint16_t(address + i));
    const mx::Item* item = mx::itemHolding(*table_, at);
    if (!item || item->access == mx::Access::kRead ||
        (item->area == mx::Area::kEeprom && torqueOn())) {
      return kAccessError;
    }
    if (at != address + i) {  // through Indirect Data: byte by byte, no value check
      ++i;
      continue;
    }
    // An item is written whole: a write that starts or ends inside one is a length error.
    if (at != item->address || i + item->size > data.size())
      return kDataLengthError;
    const std::int64_t value = decode(&data[i], item->size, item->is_signed);
    if (value < item->min || value > item->max)
      return kDataRangeError;
    if (item->address == mx::kOperatingMode && !validOperatingMode(value))
      return kDataRangeError;
    const std::int64_t mode = valueAt(mx::kOperatingMode, 1);
    if (item->address == mx::kGoalPosition && mode == 3 &&
        (value < valueAt(mx::kMinPositionLimit, 4) || value > valueAt(mx::kMaxPositionLimit, 4))) {
      return kDataLimitError;
    }
    if (item->address == mx::kGoalVelocity && std::abs(value) > valueAt(mx::kVelocityLimit, 4))
      return kDataLimitError;
    if (item->address == mx::kGoalPwm && std::abs(value) > valueAt(mx::kPwmLimit, 2))
      return kDataLimitError;
    if (item->address == mx::kGoalCurrent && std::abs(value) > valueAt(mx::kCurrentLimit, 2))
      return kDataLimitError;
    i += item->size;
  }
  return kOk;
}

std::uint8_t EmulatedServo::write(std::uint16_t address, const Bytes& data) {
  if (const std::uint8_t error = checkWrite(address, data); error != kOk)
    return error;
  for (std::size_t i = 0; i < data.size(); ++i)
    memory_[resolve(std::uint16_t(address + i))] = data[i];
  if (shut_down_)
    memory_[mx::kTorqueEnable] = 0;  // until a reboot, as after a shutdown
  const bool wrote_torque =
      address <= mx::kTorqueEnable && address + data.size() > mx::kTorqueEnable;
  if (wrote_torque && torqueOn() && valueAt(mx::kOperatingMode, 1) == 3) {
    // Torque on in position mode brings Present Position back into one turn.
    const std::int64_t p = valueAt(mx::kPresentPosition, 4);
    store(mx::kPresentPosition, 4, ((p % 4096) + 4096) % 4096);
  }
  return kOk;
}

void EmulatedServo::reboot() {
  const std::int32_t position = std::int32_t(valueAt(mx::kPresentPosition, 4));
  setInitial(mx::Area::kRam);
  shut_down_ = false;
  // The goal is where the servo stands, so it does not jump when the torque comes back on.
  store(mx::kPresentPosition, 4, ((position % 4096) + 4096) % 4096);
  store(mx::kGoalPosition, 4, valueAt(mx::kPresentPosition, 4));
  store(mx::kPositionTrajectory, 4, valueAt(mx::kPresentPosition, 4));
}

void EmulatedServo::raiseHardwareError(std::uint8_t bits) {
  memory_[mx::kHardwareErrorStatus] |= bits;
  if (bits & memory_[mx::kShutdown]) {
    shut_down_ = true;
    memory_[mx::kTorqueEnable] = 0;
  }
}

void EmulatedServo::measure(const ServoMeasurement& m) {
  store(mx::kPresentPosition, 4, m.position);
  store(mx::kPresentVelocity, 4, m.velocity);
  store(mx::kPresentCurrent, 2, m.current);
  store(mx::kPresentPwm, 2, m.pwm);
  store(mx::kVelocityTrajectory, 4, m.velocity_trajectory);
  store(mx::kPositionTrajectory, 4, m.position_trajectory);
  store(mx::kPresentInputVoltage, 2, m.input_voltage);
  store(mx::kPresentTemperature, 1, m.temperature);
  store(mx::kMoving, 1, m.moving ? 1 : 0);
  store(mx::kRealtimeTick, 2, m.realtime_tick_ms % 32768);
  if (m.temperature > temperatureLimit())
    raiseHardwareError(mx::kOverheatingError);
  const std::uint16_t v = m.input_voltage;
  if (v > valueAt(mx::kMaxVoltageLimit, 2) || v < valueAt(mx::kMinVoltageLimit, 2))
    raiseHardwareError(mx::kInputVoltageError);
}

}  // namespace dyret::hw
