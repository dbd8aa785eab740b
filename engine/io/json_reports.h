#pragma once

#include <string>

#include "engine/kinematics/gait_analysis.h"
#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// {"reachable": true, "coxa_rad": ..., "femur_rad": ..., "tibia_rad": ...} or
/// {"reachable": false, "reason": "..."}.
std::string ikResultJson(const IkResult& result);

/// The robot: name, mass, legs (hip position, joints, link lengths at the morphology), joints.
std::string robotModelJson(const RobotModel& model, const Morphology& morphology,
                           const std::string& source);

/// A gait's analysis: speed against the cap, reachability, peak joint speeds against limits.
std::string gaitAnalysisJson(const GaitAnalysis& analysis);

}  // namespace dyret
