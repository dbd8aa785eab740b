#include "engine/gait/start_pose_adjuster.h"

#include <gtest/gtest.h>

#include "engine/gait/gait_planner.h"

namespace dyret {
namespace {

TEST(StartPoseAdjuster, MovesOneLegAtATimeAndEndsAtTheGoal) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  std::array<Eigen::Vector3d, 4> rest, goal = planner.footTargets(0.0);
  for (Leg leg : kAllLegs) {
    rest[legIndex(leg)] = planner.restTarget(leg);
  }
  StartPoseAdjuster adjuster(rest, goal);
  std::array<Eigen::Vector3d, 4> targets, previous = rest;
  int ticks = 0;
  while (adjuster.next(targets)) {
    int lifted = 0;
    for (int i = 0; i < 4; ++i) {
      lifted += targets[i].z() > goal[i].z() + 1.0 ? 1 : 0;
      // No foot jumps: at most the carry speed per tick (the last tick snaps to the goal).
      if (ticks + 1 < adjuster.totalTicks()) {
        EXPECT_LE((targets[i] - previous[i]).norm(), 15.0 + 1e-9);
      }
    }
    EXPECT_LE(lifted, 1);
    previous = targets;
    ++ticks;
  }
  EXPECT_EQ(ticks, adjuster.totalTicks());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(targets[i], goal[i]);
  }
  // About 1 s per leg at 50 Hz.
  EXPECT_GT(ticks, 100);
  EXPECT_LT(ticks, 400);
}

}  // namespace
}  // namespace dyret
