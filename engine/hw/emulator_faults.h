#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dyret::hw {

/// A scripted fault of the emulated robot. Evaluations are counted by the length commands (not
/// the homing one) the emulator receives, from 1: every attempt starts with one.
struct EmulatorFault {
  enum class Kind { kFall, kOverheat, kLinkDrop, kStuckActuator, kHardwareError, kNoise };
  Kind kind{Kind::kFall};
  int at_evaluation{1};
  int servo{4};                ///< overheat, hardware_error: which servo (0-11)
  double temperature_c{75.0};  ///< overheat
  double seconds{3.0};  ///< link_drop: how long the servo bus is silent; noise: how long it lasts
  int actuator{1};      ///< stuck_actuator: 0-7 (FLf, FLt, FRf, FRt, BRf, BRt, BLf, BLt)
  std::uint8_t bits{0x20};  ///< hardware_error: Hardware Error Status bits (0x20 overload)
};

std::string faultKindName(EmulatorFault::Kind kind);

}  // namespace dyret::hw
