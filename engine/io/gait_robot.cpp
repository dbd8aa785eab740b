#include "engine/io/gait_robot.h"

#include "engine/core/error.h"
#include "engine/io/robot_revision_file.h"

namespace dyret {

RobotRevision robotForGait(const GaitFile& file, const std::string& file_name,
                           const std::string& option) {
  if (!option.empty()) {
    return resolveRobotRevision(option, "--robot");
  }
  if (!file.robot) {
    return resolveRobotRevision(kDefaultRobotRevision);
  }
  for (const std::string& name : bundledRobotRevisions()) {
    if (*file.robot == name) {
      return resolveRobotRevision(name);
    }
  }
  throw ConfigError(file_name + ": robot: '" + *file.robot +
                    "' is not a bundled robot revision (dyret-2018, dyret-2019); name one with "
                    "--robot");
}

Morphology gaitMorphologyOn(const RobotRevision& robot, const GaitFile& file,
                            const std::string& file_name) {
  try {
    return Morphology::perLeg(file.morphology.legs(), robot.limits);
  } catch (const ConfigError& error) {
    throw ConfigError(file_name + ": " + error.what() + " (robot " + robot.name + ")");
  }
}

}  // namespace dyret
