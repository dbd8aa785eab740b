#pragma once

#include <cstdint>

#include "engine/hw/byte_order.h"

namespace dyret::hw::mx {

// The MX-106(2.0) / MX-64(2.0) control table as DyRET used it (hardware-protocols.md §2,
// dyret-facts.md §6.2). Both models share addresses and units.

enum Address : std::uint16_t {
  kModelNumber = 0,
  kFirmwareVersion = 6,
  kId = 7,
  kBaudRate = 8,
  kReturnDelayTime = 9,
  kOperatingMode = 11,
  kMovingThreshold = 24,
  kTemperatureLimit = 31,
  kMaxVoltageLimit = 32,
  kMinVoltageLimit = 34,
  kPwmLimit = 36,
  kCurrentLimit = 38,
  kVelocityLimit = 44,
  kMaxPositionLimit = 48,
  kMinPositionLimit = 52,
  kShutdown = 63,
  kTorqueEnable = 64,
  kLed = 65,
  kStatusReturnLevel = 68,
  kHardwareErrorStatus = 70,
  kPositionDGain = 80,
  kPositionIGain = 82,
  kPositionPGain = 84,
  kGoalPwm = 100,
  kGoalCurrent = 102,
  kGoalVelocity = 104,
  kProfileAcceleration = 108,
  kProfileVelocity = 112,
  kGoalPosition = 116,
  kRealtimeTick = 120,
  kMoving = 122,
  kMovingStatus = 123,
  kPresentPwm = 124,
  kPresentCurrent = 126,
  kPresentVelocity = 128,
  kPresentPosition = 132,
  kVelocityTrajectory = 136,
  kPositionTrajectory = 140,
  kPresentInputVoltage = 144,
  kPresentTemperature = 146,
};

inline constexpr std::uint16_t kModelMx106 = 321;
inline constexpr std::uint16_t kModelMx64 = 311;
/// Baud Rate (8) code 3: 1 Mbps, DyRET's bus speed.
inline constexpr std::uint8_t kBaud1Mbps = 3;

/// The block DyRET sync-reads every loop: addresses 124..146.
inline constexpr std::uint16_t kStateBlockAddress = kPresentPwm;
inline constexpr std::uint16_t kStateBlockLength = 23;

/// Hardware Error Status (70) bits, by the e-Manual's masks. (The robot's own node declares its
/// HwError bitfield most-significant bit first and so names an overload "overheating"; these
/// masks are the manual's and stay.)
enum HardwareError : std::uint8_t {
  kInputVoltageError = 0x01,
  kOverheatingError = 0x04,
  kMotorEncoderError = 0x08,
  kElectricalShockError = 0x10,
  kOverloadError = 0x20,
};

/// One servo's state block, in SI units.
struct ServoState {
  double pwm_fraction{0.0};
  double current_a{0.0};
  double velocity_rad_per_s{0.0};
  double position_rad{0.0};
  std::int32_t position_raw{2048};
  double voltage_v{0.0};
  double temperature_c{0.0};
};

/// DyRET's angle mapping: raw 2048 is 0 rad; commands scale by 4095, feedback by 2048/pi (the
/// robot's own slightly asymmetric pair, kept so a real robot sees what its software sent).
std::int32_t angleToRaw(double angle_rad);
double rawToAngle(std::int32_t raw);

/// Decodes the 23-byte block; false when it is not 23 bytes.
bool decodeStateBlock(const Bytes& data, ServoState& out);

inline constexpr double kVelocityUnitRadPerS = 0.229 * 2.0 * 3.14159265358979323846 / 60.0;
inline constexpr double kCurrentUnitA = 0.00336;

}  // namespace dyret::hw::mx
