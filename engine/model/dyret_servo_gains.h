#pragma once

#include <cstdint>

namespace dyret {

// What DyRET's own hardware node writes to its servos (dyret_hardware, hardware_manager.cpp:
// setServoPIDs at start-up and after a restart, setLowSpeed after a restart), in one place for
// the host, the emulator's checks and the simulation's defaults.

/// Position PID gains in control-table units (Position P/I/D Gain, 84/82/80).
struct PositionGains {
  std::uint16_t p{0};
  std::uint16_t i{0};
  std::uint16_t d{0};
};

/// The node asks for P = 8.0 (coxa) and 6.6 (femur, tibia), I = 0 and D = 0.05, and writes
/// trunc(P x 128), trunc(I x 0) and trunc(D x 16): 1024 and 844, 0, 0.
inline constexpr PositionGains kCoxaGains{1024, 0, 0};
inline constexpr PositionGains kFemurTibiaGains{844, 0, 0};
constexpr PositionGains gainsForJoint(int joint_in_leg) {
  return joint_in_leg == 0 ? kCoxaGains : kFemurTibiaGains;
}

/// Profile Velocity (112) after a restart: 10 x 0.229 rpm, so the servos creep back to their
/// goals. At start-up the node leaves it at the factory 0 (no profile).
inline constexpr std::uint32_t kRestartProfileVelocity = 10;
/// Profile Velocity for a walk: none (the experiments set their speed through the node's speed
/// service; the walking gaits are limited by the servos themselves).
inline constexpr std::uint32_t kWalkingProfileVelocity = 0;

}  // namespace dyret
