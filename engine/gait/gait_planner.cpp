#include "engine/gait/gait_planner.h"

#include <algorithm>

#include "engine/gait/wag.h"

namespace dyret {

GaitPlanner::GaitPlanner(const GaitParams& gait, const Morphology& morphology,
                         const ControllerRules& rules, WalkDirection direction)
    : gait_(gait),
      morphology_(morphology),
      rules_(rules),
      direction_(direction),
      foot_path_(makeFootPath(gait, rules.fixed_lift_duration)),
      wag_(wagParams(gait)) {
  for (Leg leg : kAllLegs) {
    ground_height_mm_[legIndex(leg)] = rules_.ground.heightMm(morphology_.leg(leg));
  }
}

double GaitPlanner::legPhase(Leg leg, double gait_phase) const {
  return dyret::legPhase(leg, gait_phase, direction_);
}

bool GaitPlanner::inSwing(Leg leg, double gait_phase) const {
  return foot_path_.inSwing(legPhase(leg, gait_phase));
}

Eigen::Vector3d GaitPlanner::footTarget(Leg leg, double gait_phase) const {
  const bool reverse = direction_ == WalkDirection::kReverse;
  Eigen::Vector3d p = foot_path_.atLegPhase(legPhase(leg, gait_phase));

  // In the robot controller's order: spread, ground height and clamp, rear-leg offset, reverse,
  // mirror, wag.
  p.x() -= kFootSpreadMm;
  const double ground = ground_height_mm_[legIndex(leg)];
  p.z() = std::max(p.z() + ground, ground);
  // The trailing pair: the back legs walking forward, the front legs walking back.
  if (isFrontLeg(leg) == reverse) {
    p.y() += rules_.rear_leg_offset_mm;
  }
  if (reverse) {
    p.y() = -p.y();
  }
  if (isRightLeg(leg)) {
    p.x() = -p.x();
  }
  const Eigen::Vector2d wag = wagOffset(wag_, gait_phase, reverse);
  p.x() += wag.x();
  p.y() += wag.y();
  return p;
}

std::array<Eigen::Vector3d, 4> GaitPlanner::footTargets(double gait_phase) const {
  std::array<Eigen::Vector3d, 4> targets;
  for (Leg leg : kAllLegs) {
    targets[legIndex(leg)] = footTarget(leg, gait_phase);
  }
  return targets;
}

Eigen::Vector3d GaitPlanner::restTarget(Leg leg) const {
  const double x = isRightLeg(leg) ? kFootSpreadMm : -kFootSpreadMm;
  return Eigen::Vector3d(x, 0.0, ground_height_mm_[legIndex(leg)]);
}

}  // namespace dyret
