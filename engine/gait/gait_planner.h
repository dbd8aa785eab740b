#pragma once

#include <Eigen/Core>
#include <array>

#include "engine/core/leg.h"
#include "engine/gait/controller_rules.h"
#include "engine/gait/foot_path.h"
#include "engine/gait/gait_params.h"
#include "engine/gait/ground_height.h"
#include "engine/gait/leg_phases.h"
#include "engine/model/morphology.h"

namespace dyret {

/// Sideways offset of every foot from the coxa axis (mm), outwards.
inline constexpr double kFootSpreadMm = 80.0;

/// Turns a gait, a morphology and the controller's rules into the four foot targets (leg frames,
/// mm) at any gait phase: spline position, spread, ground height and clamp, rear-leg offset,
/// reverse, right-leg mirroring, wag. The gait does not adapt to the morphology: only the ground height follows it.
class GaitPlanner {
 public:
  GaitPlanner(const GaitParams& gait, const Morphology& morphology,
              const ControllerRules& rules = {},
              WalkDirection direction = WalkDirection::kForward);

  /// Foot target of one leg at gait phase t (periods since the start; any real number).
  Eigen::Vector3d footTarget(Leg leg, double gait_phase) const;
  std::array<Eigen::Vector3d, 4> footTargets(double gait_phase) const;
  /// Feet under the hips, spread apart, on the ground: where the robot stands before walking.
  Eigen::Vector3d restTarget(Leg leg) const;

  double legPhase(Leg leg, double gait_phase) const;
  bool inSwing(Leg leg, double gait_phase) const;
  double groundHeightMm(Leg leg) const { return ground_height_mm_[legIndex(leg)]; }

  const GaitParams& gait() const { return gait_; }
  const Morphology& morphology() const { return morphology_; }
  const GroundHeightRule& groundRule() const { return rules_.ground; }
  const ControllerRules& rules() const { return rules_; }
  WalkDirection direction() const { return direction_; }
  double frequencyHz() const { return dyret::frequencyHz(gait_); }

 private:
  GaitParams gait_;
  Morphology morphology_;
  ControllerRules rules_;
  WalkDirection direction_;
  FootPath foot_path_;
  WagParams wag_;
  std::array<double, 4> ground_height_mm_{};
};

}  // namespace dyret
