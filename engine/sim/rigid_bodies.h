#pragma once

#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"
#include "engine/model/servo_spec.h"

namespace dyret {

/// A rigid part of the simulated robot (either engine's): the base, or a link behind a moving
/// joint, with every URDF link rigidly attached to it merged in.
struct RigidBody {
  int parent_body{-1};
  int joint{-1};  ///< URDF joint in front of it (-1 for the base)
  bool prismatic{false};
  Eigen::Isometry3d joint_frame_in_parent{Eigen::Isometry3d::Identity()};
  std::vector<std::pair<int, Eigen::Isometry3d>> members;  ///< URDF link, its pose in the body
  double mass_kg{0.0};
  Eigen::Vector3d com_m{Eigen::Vector3d::Zero()};
  Eigen::Vector3d principal_inertia{Eigen::Vector3d::Zero()};
};

/// The robot as rigid bodies: one per moving joint (and the base), each URDF link merged into
/// the body in front of its first moving joint. Prismatic extensions are moving joints only when
/// `extensions_as_joints`; otherwise they are baked in at the morphology's lengths. Bodies come
/// parents first; `body_of_link` gets each URDF link's body.
std::vector<RigidBody> splitIntoBodies(const RobotModel& model, const Morphology& morphology,
                                       bool extensions_as_joints, std::vector<int>& body_of_link);

/// Adds each servo's rotor inertia (`servos`: coxa, femur, tibia of every leg) to the body its
/// joint turns, about the joint's axis, for an engine without joint-space armature (Bullet). The
/// rotor then also turns with the body when its parent rotates, which a geared rotor barely does.
void addRotorInertiaToBodies(std::vector<RigidBody>& bodies, const RobotModel& model,
                             const LegServos& servos);

}  // namespace dyret
