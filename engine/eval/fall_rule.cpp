#include "engine/eval/fall_rule.h"

#include <cmath>

#include "engine/core/format.h"

namespace dyret {

std::optional<Fall> FallRule::check(const TiltSample& sample) const {
  if (!std::isfinite(sample.tilt_rad)) {
    return Fall{Fall::Kind::kDiverged, "the simulation diverged"};
  }
  if (sample.tilt_rad > tilt_limit_rad_) {
    return Fall{Fall::Kind::kTilted, "tilted " + formatFixed(sample.tilt_rad, 2) + " rad (limit " +
                                         formatFixed(tilt_limit_rad_, 2) +
                                         ") at t = " + formatFixed(sample.time_s, 2) + " s"};
  }
  if (sample.body_on_ground) {
    return Fall{Fall::Kind::kBodyOnGround,
                "body touched the ground at t = " + formatFixed(sample.time_s, 2) + " s"};
  }
  return std::nullopt;
}

std::vector<TiltSample> tiltSamplesOf(const std::vector<ImuSample>& imu) {
  std::vector<TiltSample> tilt;
  tilt.reserve(imu.size());
  for (const ImuSample& s : imu) {
    tilt.push_back({s.time_s, tiltOf(s.attitude), false});
  }
  return tilt;
}

}  // namespace dyret
