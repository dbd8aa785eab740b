#include "engine/sim/physics_world.h"

#include <algorithm>

namespace dyret {

double standingBaseHeightM(const RobotModel& model, const Morphology& morphology,
                           const std::array<LegAngles, 4>& angles, double clearance_m) {
  double lowest = 0.0;
  for (const auto& leg : model.legs()) {
    const LegGeometry geometry = LegGeometry::fromModel(leg.lengths, morphology.leg(leg.leg));
    const Eigen::Vector3d foot_mm = legForwardKinematics(angles[legIndex(leg.leg)], geometry);
    lowest = std::min(lowest, leg.hip_position_m.z() + foot_mm.z() / 1000.0);
  }
  return -lowest + clearance_m;
}

}  // namespace dyret
