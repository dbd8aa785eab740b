#include "engine/sim/control_ticks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace dyret {
namespace {

/// The steps of `ticks` ticks in a row, checking each lasts `low` or `low + 1` steps.
std::int64_t walkTicks(ControlTicks& ticks, int count, int low) {
  std::int64_t steps = 0;
  for (int i = 0; i < count; ++i) {
    const int n = ticks.nextTickSteps();
    EXPECT_TRUE(n == low || n == low + 1) << "tick " << i << ": " << n << " steps";
    steps += n;
  }
  return steps;
}

// dyret-2018's 30 Hz on the default 1/250 s step: 8 or 9 steps a tick, 250 steps a second.
TEST(ControlTicks, KeepTheRobotsRateOnAStepThatDoesNotDivideIt) {
  ControlTicks ticks(30.0, 1.0 / 250.0);
  EXPECT_DOUBLE_EQ(ticks.periodS(), 1.0 / 30.0);
  EXPECT_EQ(walkTicks(ticks, 30, 8), 250);
  EXPECT_EQ(walkTicks(ticks, 300, 8), 2500);
  ControlTicks fine(30.0, 0.001);
  EXPECT_EQ(walkTicks(fine, 30, 33), 1000);
}

// Never more than half a step from the nominal tick times, however long the walk.
TEST(ControlTicks, DoNotDriftFromTheNominalTimes) {
  const double step = 1.0 / 250.0;
  ControlTicks ticks(30.0, step);
  std::int64_t steps = 0;
  for (int k = 1; k <= 100000; ++k) {
    steps += ticks.nextTickSteps();
    ASSERT_LE(std::abs(double(steps) * step - k / 30.0), 0.5 * step + 1e-12) << "tick " << k;
  }
}

TEST(ControlTicks, AWholeNumberOfStepsIsThatNumberEveryTick) {
  ControlTicks ticks(50.0, 0.004);
  EXPECT_DOUBLE_EQ(ticks.periodS(), 0.02);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(ticks.nextTickSteps(), 5) << i;
  }
  ControlTicks sixths(50.0, 1.0 / 300.0);  // 1 / (50 / 300) is 5.999999999999999 in doubles
  for (int i = 0; i < 100000; ++i) {
    ASSERT_EQ(sixths.nextTickSteps(), 6) << i;
  }
}

TEST(ControlTicks, ARateAboveThePhysicsGetsOneStepATick) {
  ControlTicks ticks(500.0, 0.004);
  EXPECT_DOUBLE_EQ(ticks.periodS(), 0.004);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(ticks.nextTickSteps(), 1);
  }
}

}  // namespace
}  // namespace dyret
