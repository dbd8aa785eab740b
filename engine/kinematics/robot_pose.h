#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// The whole robot's forward kinematics: the world pose of every URDF link frame (indexed as
/// RobotModel::links()) for the base at `base_pose`, the servos at `angles` (controller
/// convention) and the legs at the morphology's extensions. Cheap (no physics), for drawing a
/// measured pose.
std::vector<Eigen::Isometry3d> linkPoses(const RobotModel& model, const Morphology& morphology,
                                         const std::array<LegAngles, 4>& angles,
                                         const Eigen::Isometry3d& base_pose);

}  // namespace dyret
