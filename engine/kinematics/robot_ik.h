#pragma once

#include <Eigen/Core>
#include <array>

#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// IK of all four legs for foot targets in their leg frames (mm). A leg whose target is out of
/// reach keeps its previous angles in `angles`, as the robot's controller skips such poses.
/// @return the number of legs out of reach.
int solveRobotIk(const RobotModel& model, const Morphology& morphology,
                 const std::array<Eigen::Vector3d, 4>& targets_mm,
                 std::array<LegAngles, 4>& angles);

}  // namespace dyret
