#pragma once

#include <cmath>
#include <numbers>

namespace dyret {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to [-pi, pi).
inline double wrapAngle(double angle_rad) {
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) {
    wrapped += 2.0 * kPi;
  }
  return wrapped - kPi;
}

inline constexpr double radPerSecToRpm(double rad_per_s) {
  return rad_per_s * 60.0 / (2.0 * kPi);
}
inline constexpr double rpmToRadPerSec(double rpm) {
  return rpm * 2.0 * kPi / 60.0;
}

}  // namespace dyret
