// The convergence table walks every cell at both steps over the seeds: identical steps agree
// exactly, a cell's figures are the means of its evaluations, and the thread count changes
// nothing. A seeded difference bounds the error by what the seeds' scatter leaves open.
#include "engine/eval/step_convergence.h"

#include <gtest/gtest.h>

#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

TEST(StepConvergence, ACellAtTheSameStepAgreesExactlyAndThreadsChangeNothing) {
  const std::vector<ConvergenceCell> cells = {{"short, base", test::preset("p2-base"), 14.8}};
  EvaluationProtocol short_walk = *findProtocol("final");
  short_walk.timeout_s = 2.0;
  const StepConvergence same =
      measureStepConvergence(test::dyretModel(), cells, short_walk, test::labCarpet(), 2, 1, 1);
  ASSERT_EQ(same.rows.size(), 1U);
  EXPECT_EQ(same.rows[0].speed_difference.rel_err, 0.0);
  EXPECT_EQ(same.rows[0].speed_m_per_min, same.rows[0].fine_speed_m_per_min);
  EXPECT_GT(same.rows[0].speed_m_per_min, 0.5);
  EXPECT_EQ(same.fine_step_s, same.step_s);

  const StepConvergence one =
      measureStepConvergence(test::dyretModel(), cells, short_walk, test::labCarpet(), 2, 4, 1);
  const StepConvergence two =
      measureStepConvergence(test::dyretModel(), cells, short_walk, test::labCarpet(), 2, 4, 2);
  EXPECT_EQ(one.rows[0].speed_m_per_min, two.rows[0].speed_m_per_min);
  EXPECT_EQ(one.rows[0].fine_speed_m_per_min, two.rows[0].fine_speed_m_per_min);
  EXPECT_DOUBLE_EQ(one.fine_step_s, one.step_s / 4);
  // The mean of the cell's own evaluations.
  EvaluationEnvironment fine = test::labCarpet();
  fine.sim.time_step_s = one.fine_step_s;
  double sum = 0.0;
  for (std::uint64_t seed : {1, 2}) {
    sum += evaluateInSimulation(test::dyretModel(), cells[0].candidate, short_walk, fine, seed)
               .speed_m_per_min;
  }
  EXPECT_DOUBLE_EQ(one.rows[0].fine_speed_m_per_min, sum / 2);
  EXPECT_GE(one.worst_speed_rel_err, one.rows[0].speed_difference.rel_err);
  // Two seeds give an interval, and the bound is never below the error it bounds.
  EXPECT_TRUE(one.rows[0].speed_difference.has_interval);
  EXPECT_GE(one.rows[0].speed_difference.rel_err_upper95, one.rows[0].speed_difference.rel_err);
  EXPECT_GE(one.worst_speed_rel_err_upper95, one.rows[0].speed_difference.rel_err_upper95);
  EXPECT_FALSE(same.rows[0].speed_difference.apart);
  EXPECT_EQ(same.rows[0].speed_difference.rel_err_upper95, 0.0);
}

TEST(SeededDifference, BoundsTheRelativeErrorOfTheMeansAndSaysWhenTheSeedsShowThemApart) {
  // Every seed 0.05 faster: the pairing sees it exactly, the two are apart.
  const SeededDifference shifted = seededDifference({1.05, 2.05, 3.05}, {1.0, 2.0, 3.0});
  EXPECT_NEAR(shifted.rel_err, 0.05 / 2.05, 1e-12);
  EXPECT_NEAR(shifted.rel_err_upper95, shifted.rel_err, 1e-9);
  EXPECT_TRUE(shifted.apart);
  EXPECT_GE(shifted.rel_err_upper95, shifted.rel_err);
  // Seeds that scatter either way around the same mean: not apart, and a wide bound.
  const SeededDifference scattered = seededDifference({1.1, 0.9, 1.05, 0.95}, {1, 1, 1, 1});
  EXPECT_NEAR(scattered.rel_err, 0.0, 1e-12);
  EXPECT_FALSE(scattered.apart);
  EXPECT_GT(scattered.rel_err_upper95, 0.05);
  // One seed: the error, and no interval to bound it with.
  const SeededDifference one = seededDifference({1.1}, {1.0});
  EXPECT_FALSE(one.has_interval);
  EXPECT_FALSE(one.apart);
  EXPECT_DOUBLE_EQ(one.rel_err_upper95, one.rel_err);
}

}  // namespace
}  // namespace dyret
