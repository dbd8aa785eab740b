#include "engine/eval/objectives.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(Objectives, PopulationStandardDeviation) {
  EXPECT_DOUBLE_EQ(populationStdDev({2, 4, 4, 4, 5, 5, 7, 9}), 2.0);
  EXPECT_DOUBLE_EQ(populationStdDev({1}), 0.0);
  EXPECT_NEAR(populationStdDev({1e9 + 1, 1e9 + 2, 1e9 + 3}), std::sqrt(2.0 / 3.0), 1e-6);
}

TEST(Objectives, StabilityByHand) {
  // roll alternates +-0.1 (sd 0.1), pitch 0, az alternates 9.81 +- 1 (sd 1).
  std::vector<ImuSample> samples;
  for (int i = 0; i < 10; ++i) {
    ImuSample s;
    s.attitude.roll_rad = i % 2 == 0 ? 0.1 : -0.1;
    s.linear_acceleration_m_per_s2 = Eigen::Vector3d(0, 0, 9.81 + (i % 2 == 0 ? 1.0 : -1.0));
    samples.push_back(s);
  }
  EXPECT_NEAR(stabilityObjective(samples), -(0.1 + 0.0) - 0.02 * 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(stabilityObjective({}), 0.0);
  // Never below the fall score.
  for (auto& s : samples) {
    s.attitude.roll_rad *= 100;
  }
  EXPECT_DOUBLE_EQ(stabilityObjective(samples), -1.0);
}

TEST(Objectives, SpeedAndCostOfTransport) {
  EXPECT_DOUBLE_EQ(speedMPerMin(1.5, 15.0), 6.0);
  EXPECT_DOUBLE_EQ(speedMPerMin(1.0, 0.0), 0.0);
  EXPECT_NEAR(*costOfTransport(100.0, 5.0, 2.0), 100.0 / (5.0 * 9.81 * 2.0), 1e-12);
  EXPECT_FALSE(costOfTransport(100.0, 5.0, 0.0).has_value());
}

}  // namespace
}  // namespace dyret
