#pragma once

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "engine/gait/gait_planner.h"
#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/servo_spec.h"
#include "engine/model/supply_voltage.h"

namespace dyret {

/// The first foot target of a gait that the leg cannot reach.
struct UnreachableTarget {
  Leg leg{Leg::kFrontLeft};
  double gait_phase{0.0};
  Eigen::Vector3d target_mm{Eigen::Vector3d::Zero()};
  IkStatus status{IkStatus::kOutOfReach};
};

/// Feasibility of a gait on a morphology, over one period.
struct GaitAnalysis {
  int samples{0};
  double voltage_v{0.0};

  bool reachable{true};  ///< every sampled foot target of every leg has an IK solution
  int unreachable_samples{0};
  std::optional<UnreachableTarget> first_unreachable;

  /// Samples whose angles leave the joint limits (+-1.57 rad on DyRET), and the largest |angle|
  /// of each joint (coxa, femur, tibia) over all legs.
  bool within_joint_limits{true};
  int joint_limit_samples{0};
  std::array<double, 3> peak_abs_angle_rad{};
  double joint_limit_rad{0.0};

  /// Peak speed of each joint (coxa, femur, tibia) of each leg (rpm), and over all legs.
  std::array<std::array<double, 3>, 4> peak_rpm_per_leg{};
  std::array<double, 3> peak_rpm{};
  double guideline_rpm{0.0};                ///< 25 rpm, what hand-designed gaits kept to
  std::array<double, 3> servo_limit_rpm{};  ///< no-load speed of each joint's servo at voltage_v
  bool within_guideline{true};
  bool within_servo_limits{true};

  double theoretical_speed_m_per_min{0.0};  ///< step length x frequency
  /// The body's speed if no foot slipped (stanceSpeedMPerMin): what a walk's speed is judged by.
  double stance_speed_m_per_min{0.0};
  double speed_cap_m_per_min{0.0};          ///< 10 m/min
  bool within_speed_cap{true};

  bool feasible() const { return reachable && within_servo_limits; }
};

/// Each leg's effective link lengths for a morphology, from the model's base lengths.
std::array<LegGeometry, 4> legGeometries(const RobotModel& model, const Morphology& morphology);
/// The same with the DyRET controller's lengths (72 / 185 / 255 mm).
std::array<LegGeometry, 4> dyretLegGeometries(const Morphology& morphology);

/// Joint speeds are what the servos are asked for between two poses the controller sends at
/// this rate (the robot's 50 Hz): the same figure whatever else samples the gait.
inline constexpr double kJointSpeedPoseRateHz = 50.0;

/// Reachability and joint limits at `samples` evenly spaced gait phases; peak joint speeds from
/// the angle change between consecutive poses at kJointSpeedPoseRateHz over one period (wrapping
/// around), so every caller (editor, `gait show`, the run reader) reports the same number. The
/// servo limits are the no-load speeds of `servos` at `voltage_v`.
GaitAnalysis analyzeGait(const GaitPlanner& planner, const std::array<LegGeometry, 4>& legs,
                         double voltage_v = kNominalSupplyV, int samples = 1000,
                         const LegJointLimits& limits = {},
                         const LegServos& servos = kDyret2019Servos);

/// The gait fields (gait_fields.h paths) an editor should mark for what the analysis found:
/// the step (or ground points) and frequency for the speed cap, the frequency for the servos,
/// the lift (or highest air point) for an unreachable foot target.
std::set<std::string> fieldsAtFault(const GaitParams& gait, const GaitAnalysis& analysis);

/// For each field fieldsAtFault() names, the failed check with its numbers and what to change
/// ("tibia 65 rpm > 55 rpm servo limit at 14.8 V; lower step length or frequency").
std::map<std::string, std::string> faultReasons(const GaitParams& gait,
                                                const GaitAnalysis& analysis);

}  // namespace dyret
