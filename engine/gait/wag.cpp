#include "engine/gait/wag.h"

#include <cmath>

#include "engine/core/angles.h"

namespace dyret {

Eigen::Vector2d wagOffset(const WagParams& wag, double gait_phase, bool reverse) {
  const double p = kWagBasePhase + wag.phase;
  const double x =
      0.5 * wag.amplitude_x_mm * std::tanh(3.0 * std::sin(2.0 * kPi * (gait_phase + p)));
  const double y =
      0.5 * wag.amplitude_y_mm *
      std::tanh(3.0 * std::sin(4.0 * kPi * gait_phase + 2.0 * kPi * (p + kWagSideOffset)));
  const double sign = reverse ? -1.0 : 1.0;
  return Eigen::Vector2d(sign * x, sign * y);
}

}  // namespace dyret
