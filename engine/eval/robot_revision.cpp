#include "engine/eval/robot_revision.h"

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

}  // namespace dyret
