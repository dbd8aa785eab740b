#pragma once

#include <cstdint>

#include "engine/hw/byte_order.h"
#include "engine/hw/mx_control_table.h"
#include "engine/hw/mx_items.h"

namespace dyret::hw {

/// What a servo measures, in control-table units, for the read-only items.
struct ServoMeasurement {
  std::int32_t position{2048};
  std::int32_t velocity{0};  ///< 0.229 rpm
  std::int16_t current{0};   ///< 3.36 mA, signed
  std::int16_t pwm{0};       ///< 885 = 100 %
  std::int32_t velocity_trajectory{0};
  std::int32_t position_trajectory{2048};
  std::uint16_t input_voltage{120};  ///< 0.1 V
  std::uint8_t temperature{25};      ///< degC
  bool moving{false};
  std::uint16_t realtime_tick_ms{0};
};

/// One emulated MX(2.0) servo's control table and the rules the firmware applies to it
/// (e-Manual, Protocol 2.0): every item stored, access rights and value ranges checked, EEPROM
/// locked while the torque is on, Indirect Data passed through to its address, a reboot that
/// restores the RAM area, and a shutdown when an armed Hardware Error Status bit is raised.
/// The servo's motion is not here: the emulator reads the settings off the table and writes the
/// measurements back.
class EmulatedServo {
 public:
  /// Protocol 2.0 error numbers a servo answers with.
  enum Error : std::uint8_t {
    kOk = 0,
    kResultFail = 1,
    kInstructionError = 2,
    kDataRangeError = 4,
    kDataLengthError = 5,
    kDataLimitError = 6,
    kAccessError = 7,
  };

  /// A servo as DyRET configured it: `id`, 1 Mbps (baud code 3), the rest at the manual's
  /// initial values.
  EmulatedServo(const mx::ModelTable& table, std::uint8_t id);

  /// Reads `length` bytes from `address` into `out`; kAccessError past the table's end.
  std::uint8_t read(std::uint16_t address, std::uint16_t length, Bytes& out) const;
  /// Writes `data` at `address`: all or nothing.
  std::uint8_t write(std::uint16_t address, const Bytes& data);
  /// Reboot: the RAM area back to its initial values (torque off, factory gains, no profile,
  /// reply level 2), the hardware error cleared; the EEPROM area is kept.
  void reboot();
  /// Raises Hardware Error Status bits; an armed one (Shutdown, 63) turns the torque off and
  /// keeps it off until a reboot.
  void raiseHardwareError(std::uint8_t bits);
  /// Writes the measured items; a temperature over the limit raises the overheating error.
  void measure(const ServoMeasurement& m);

  const mx::ModelTable& table() const { return *table_; }
  std::uint8_t id() const { return byteAt(mx::kId); }
  std::uint16_t modelNumber() const { return std::uint16_t(valueAt(mx::kModelNumber, 2)); }
  std::uint8_t firmwareVersion() const { return byteAt(mx::kFirmwareVersion); }
  bool torqueOn() const { return byteAt(mx::kTorqueEnable) != 0; }
  std::uint8_t statusReturnLevel() const { return byteAt(mx::kStatusReturnLevel); }
  std::uint8_t hardwareError() const { return byteAt(mx::kHardwareErrorStatus); }
  /// The ERR byte's alert bit: set while a hardware error is.
  bool alert() const { return hardwareError() != 0; }
  std::int32_t goalPosition() const { return std::int32_t(valueAt(mx::kGoalPosition, 4)); }
  std::uint16_t positionPGain() const { return std::uint16_t(valueAt(mx::kPositionPGain, 2)); }
  std::uint16_t positionIGain() const { return std::uint16_t(valueAt(mx::kPositionIGain, 2)); }
  std::uint16_t positionDGain() const { return std::uint16_t(valueAt(mx::kPositionDGain, 2)); }
  std::uint32_t profileVelocity() const { return std::uint32_t(valueAt(mx::kProfileVelocity, 4)); }
  std::uint32_t profileAcceleration() const { return std::uint32_t(valueAt(mx::kProfileAcceleration, 4)); }
  std::uint8_t temperatureLimit() const { return byteAt(mx::kTemperatureLimit); }
  /// Return Delay Time in microseconds.
  int returnDelayUs() const { return 2 * int(byteAt(mx::kReturnDelayTime)); }
  /// An item's value (little-endian; sign-extended where the item is signed).
  std::int64_t valueAt(std::uint16_t address, std::uint8_t size) const;

 private:
  std::uint8_t byteAt(std::uint16_t address) const { return memory_[address]; }
  void store(std::uint16_t address, std::uint8_t size, std::int64_t value);
  /// The table address a byte access really goes to (Indirect Data resolved).
  std::uint16_t resolve(std::uint16_t address) const;
  std::uint8_t checkWrite(std::uint16_t address, const Bytes& data) const;
  void setInitial(mx::Area area);

  const mx::ModelTable* table_;
  Bytes memory_;
  bool shut_down_{false};
};

}  // namespace dyret::hw
