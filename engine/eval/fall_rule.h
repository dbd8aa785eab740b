#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/eval/robot_backend.h"

namespace dyret {

/// How an evaluation fell.
struct Fall {
  enum class Kind { kTilted, kBodyOnGround, kDiverged };
  Kind kind{Kind::kTilted};
  std::string reason;
};

/// The one fall rule of every evaluation, simulated or on the robot: the body tilting further
/// than the protocol's limit, or touching the ground; a simulation whose state is no longer
/// finite has diverged.
class FallRule {
 public:
  explicit FallRule(double tilt_limit_rad) : tilt_limit_rad_(tilt_limit_rad) {}
  std::optional<Fall> check(const TiltSample& sample) const;

 private:
  double tilt_limit_rad_;
};

/// The tilt of each IMU sample (a robot without ground truth reads its tilt from the IMU).
std::vector<TiltSample> tiltSamplesOf(const std::vector<ImuSample>& imu);

}  // namespace dyret
