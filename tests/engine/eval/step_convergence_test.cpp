// The convergence table walks every cell at both steps over the seeds: identical steps agree
// exactly, a cell's figures are the means of its evaluations, and the thread count changes
// nothing.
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
  EXPECT_EQ(same.rows[0].speed_rel_err, 0.0);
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
  EXPECT_GE(one.worst_speed_rel_err, one.rows[0].speed_rel_err);
}

}  // namespace
}  // namespace dyret
