#include "engine/kinematics/robot_ik.h"

namespace dyret {

int solveRobotIk(const RobotModel& model, const Morphology& morphology,
                 const std::array<Eigen::Vector3d, 4>& targets_mm,
                 std::array<LegAngles, 4>& angles) {
  int unreachable = 0;
  // Limits are not enforced here: the robot's own software sends angles beyond them with a
  // warning; safety gates for hardware live elsewhere.
  const LegJointLimits no_limits{-10.0, 10.0};
  for (Leg leg : kAllLegs) {
    const int i = legIndex(leg);
    const LegGeometry geometry =
        LegGeometry::fromModel(model.leg(leg).lengths, morphology.leg(leg));
    const IkResult result = solveLegIk(leg, targets_mm[i], geometry, no_limits);
    if (result.reachable()) {
      angles[i] = result.angles;
    } else {
      ++unreachable;
    }
  }
  return unreachable;
}

}  // namespace dyret
