// engine/kinematics: closed-form forward and inverse kinematics of one DyRET leg with telescopic
// femur and tibia, and the reachability / joint-speed analysis of a gait. Depends on core/,
// model/ and gait/ (for the analysis), and Eigen.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "engine/core/leg.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// Effective link lengths of one leg (mm): base lengths plus the current extensions.
struct LegGeometry {
  double coxa_offset_mm{72.0};  ///< coxa roll axis to femur pitch axis
  double femur_mm{185.0};       ///< femur pitch axis to knee axis
  double tibia_mm{255.0};       ///< knee axis to the sole of the foot

  /// The controller's DyRET lengths with the given extensions (negative extensions count as 0,
  /// as the robot's controller clamps measured lengths).
  static LegGeometry dyret(const LegExtension& extension = {});
  static LegGeometry fromModel(const LegLengths& base, const LegExtension& extension);
};

/// The three joint angles of one leg (rad), in the controller's convention: the coxa turns the
/// foot towards -x when positive, the femur and tibia move it backwards (-y) when positive.
struct LegAngles {
  double coxa_rad{0.0};
  double femur_rad{0.0};
  double tibia_rad{0.0};
};

/// Limits of the three revolute joints (rad).
struct LegJointLimits {
  double lower_rad{-1.57};
  double upper_rad{1.57};
};

enum class IkStatus { kSolved, kOutOfReach, kBeyondJointLimits };

std::string_view ikStatusName(IkStatus status);

/// The outcome of inverse kinematics: a result, never an exception. A target beyond the joint
/// limits is still reachable (the robot's own software warns and sends it); safety gates decide
/// what to do with it.
struct IkResult {
  IkStatus status{IkStatus::kOutOfReach};
  LegAngles angles;  ///< meaningful when reachable()
  bool reachable() const { return status != IkStatus::kOutOfReach; }
  bool withinLimits() const { return status == IkStatus::kSolved; }
};

/// Closed-form IK in the leg frame (origin at the coxa axis; x lateral +right, y forward, z up;
/// mm). Front legs put the knee behind the hip, rear legs in front of it. Angles are wrapped to
/// [-pi, pi). A target out of reach, or whose angles exceed `limits`, is reported in the status.
IkResult solveLegIk(Leg leg, const Eigen::Vector3d& target_mm, const LegGeometry& geometry,
                    const LegJointLimits& limits = {});

/// Foot (sole) position in the leg frame (mm) for the given angles.
Eigen::Vector3d legForwardKinematics(const LegAngles& angles, const LegGeometry& geometry);

}  // namespace dyret
