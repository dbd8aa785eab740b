#include "engine/gait/start_pose_adjuster.h"

#include <algorithm>
#include <cmath>

#include "engine/core/leg.h"

namespace dyret {

namespace {

constexpr double kStepDownMmPerTick = 2.5;
constexpr double kLeanMmPerTick = 5.0;
constexpr double kLiftMmPerTick = 5.0;
constexpr double kCarryMmPerTick = 15.0;
constexpr double kLiftHeightMm = 60.0;
constexpr double kLeanMm = 20.0;

using Pose = std::array<Eigen::Vector3d, 4>;

/// Appends the ticks that move every foot from `from` to `to` at `step` mm per tick.
void moveTo(std::vector<Pose>& out, Pose& from, const Pose& to, double step) {
  double longest = 0.0;
  for (int i = 0; i < 4; ++i) {
    longest = std::max(longest, (to[i] - from[i]).norm());
  }
  const int ticks = static_cast<int>(std::ceil(longest / step));
  const Pose start = from;
  for (int t = 1; t <= ticks; ++t) {
    Pose pose;
    for (int i = 0; i < 4; ++i) {
      pose[i] = start[i] + (to[i] - start[i]) * (double(t) / ticks);
    }
    out.push_back(pose);
  }
  from = to;
}

}  // namespace

StartPoseAdjuster::StartPoseAdjuster(const Pose& current, const Pose& goal) {
  Pose pose = current;
  // Every foot to the goal's ground height where it stands.
  Pose down = pose;
  for (int i = 0; i < 4; ++i) {
    down[i].z() = goal[i].z();
  }
  moveTo(waypoints_, pose, down, kStepDownMmPerTick);

  // Lean offsets per leg being moved: the feet shift towards that leg, the body away from it.
  const Leg order[] = {Leg::kFrontRight, Leg::kFrontLeft, Leg::kBackLeft, Leg::kBackRight};
  for (Leg leg : order) {
    const int moving = legIndex(leg);
    const Eigen::Vector3d lean(isRightLeg(leg) ? kLeanMm : -kLeanMm,
                               isFrontLeg(leg) ? kLeanMm : -kLeanMm, 0);
    Pose leaned = pose;
    for (auto& foot : leaned) {
      foot += lean;
    }
    moveTo(waypoints_, pose, leaned, kLeanMmPerTick);
    Pose lifted = pose;
    lifted[moving].z() = goal[moving].z() + kLiftHeightMm;
    moveTo(waypoints_, pose, lifted, kLiftMmPerTick);
    Pose carried = pose;
    carried[moving].x() = goal[moving].x() + lean.x();
    carried[moving].y() = goal[moving].y() + lean.y();
    moveTo(waypoints_, pose, carried, kCarryMmPerTick);
    Pose set_down = pose;
    set_down[moving].z() = goal[moving].z();
    moveTo(waypoints_, pose, set_down, kStepDownMmPerTick);
    Pose back = pose;
    for (auto& foot : back) {
      foot -= lean;
    }
    moveTo(waypoints_, pose, back, kLeanMmPerTick);
  }
  waypoints_.push_back(goal);
}

bool StartPoseAdjuster::next(Pose& targets) {
  if (next_ >= waypoints_.size()) {
    return false;
  }
  targets = waypoints_[next_++];
  return true;
}

}  // namespace dyret
