#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"

namespace dyret {

/// Loads a URDF into an immutable RobotModel and finds its four legs.
///
/// A leg is found by the DyRET joint names: revolute `{fl,fr,br,bl}_joint{0,1,2}` (coxa roll,
/// femur pitch, tibia pitch) and optional prismatic `{leg}_ext0` (femur) and `{leg}_ext1` (tibia).
/// The coxa axis must be parallel to the body's y axis and the femur and tibia axes to its x axis,
/// as the closed-form leg kinematics assume; the foot is the link with a sphere collision shape.
/// @param warnings receives non-fatal issues (for example ignored mesh shapes); may be null.
/// @throws ModelError naming the file and the reason (urdfdom's own message where it failed).
RobotModel loadRobotModel(const std::filesystem::path& urdf_path,
                          std::vector<std::string>* warnings = nullptr);

/// The same from URDF text; `source_name` names it in error messages.
RobotModel parseRobotModel(const std::string& urdf_xml, const std::string& source_name,
                           std::vector<std::string>* warnings = nullptr);

}  // namespace dyret
