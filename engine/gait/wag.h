#pragma once

#include <Eigen/Core>

#include "engine/gait/gait_params.h"

namespace dyret {

/// The controller's fixed phase offset of the wag against the gait.
inline constexpr double kWagBasePhase = 0.91;
/// Offset of the side-to-side wag against the front-to-back one (periods).
inline constexpr double kWagSideOffset = 0.43;

/// Body-sway offset (mm, x and y) added to every foot target at gait phase t (periods):
/// x = Ax/2 tanh(3 sin(2 pi (t + p))), y = Ay/2 tanh(3 sin(4 pi t + 2 pi (p + 0.43))),
/// with p = 0.91 + wag phase. Both are negated when walking in reverse.
Eigen::Vector2d wagOffset(const WagParams& wag, double gait_phase, bool reverse = false);

}  // namespace dyret
