#include "engine/eval/robot_revision.h"

#include "engine/core/error.h"
#include "engine/core/resource_paths.h"

namespace dyret {

std::filesystem::path RobotRevision::urdfPath() const {
  return urdf.empty() ? bundledRobotUrdf() : urdf;
}

Candidate RobotRevision::candidate(const GaitParams& gait, const Morphology& morphology,
                                   const std::optional<GroundHeightRule>& ground) const {
  return Candidate{gait, morphology, ground.value_or(rules.ground), rules.rear_leg_offset_mm,
                   rules.fixed_lift_duration};
}

std::string RobotRevision::missingTerrainSensors() const {
  if (sensors.sensesTerrain()) {
    return "";
  }
  const std::string missing =
      !sensors.foot_force_sensors && !sensors.terrain_camera
          ? "no foot force sensors and no terrain camera"
          : (!sensors.foot_force_sensors ? "no foot force sensors" : "no terrain camera");
  return "the robot " + name + " has " + missing +
         " (its revision file's sensors), so it cannot sense the terrain";
}

void RobotRevision::requireTerrainSensors(const std::string& what) const {
  if (const std::string missing = missingTerrainSensors(); !missing.empty()) {
    throw ConfigError(what + ": " + missing);
  }
}

}  // namespace dyret
