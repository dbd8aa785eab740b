// The bundled DyRET's rest pose: the joint angles of the default gait's rest targets, for the
// world tests of each physics engine.
#pragma once

#include <gtest/gtest.h>

#include <array>

#include "engine/gait/gait_planner.h"
#include "engine/kinematics/robot_ik.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret::test {

inline std::array<LegAngles, 4> restAngles(const Morphology& morphology) {
  const GaitPlanner planner(HighLevelGait{}, morphology);
  std::array<Eigen::Vector3d, 4> feet;
  for (Leg leg : kAllLegs)
    feet[legIndex(leg)] = planner.restTarget(leg);
  std::array<LegAngles, 4> angles{};
  EXPECT_EQ(solveRobotIk(dyretModel(), morphology, feet, angles), 0);
  return angles;
}

}  // namespace dyret::test
