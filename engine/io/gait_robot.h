#pragma once

#include <string>

#include "engine/eval/robot_revision.h"
#include "engine/io/gait_file.h"

namespace dyret {

/// The robot a gait file is walked on: `option` (a --robot value) when given, else the robot the
/// file names, else dyret-2019. @throws ConfigError naming the option or the file.
RobotRevision robotForGait(const GaitFile& file, const std::string& file_name,
                           const std::string& option);

/// The file's morphology, checked against the robot's leg-length ranges.
/// @throws ConfigError "<file>: morphology: ... (robot <name>)"
Morphology gaitMorphologyOn(const RobotRevision& robot, const GaitFile& file,
                            const std::string& file_name);

}  // namespace dyret
