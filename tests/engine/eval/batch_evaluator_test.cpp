#include "engine/eval/batch_evaluator.h"

#include <gtest/gtest.h>

#include "engine/io/json_reports.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/physics_engines.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

std::string withoutWallTime(std::string json) {
  const auto at = json.find("\"wall_s\"");
  const auto end = json.find('\n', at);
  return json.erase(at, end - at);
}

class BatchEvaluatorOnEachEngine : public ::testing::TestWithParam<test::PhysicsSetup> {};

TEST_P(BatchEvaluatorOnEachEngine, ResultsAreIdenticalAtOneAndTwoThreads) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  std::vector<BatchItem> items;
  for (int i = 0; i < 4; ++i) {
    HighLevelGait gait;
    gait.step_length_mm = 140 + 20 * i;
    gait.frequency_hz = 0.25 + 0.05 * i;
    items.push_back(
        {Candidate{gait, Morphology::uniform(10.0 * i, 20.0 * i, MorphologyLimits{}), {}},
         static_cast<std::uint64_t>(100 + i)});
  }
  EvaluationEnvironment environment;
  GetParam().applyTo(environment.sim);
  const auto protocol = *findProtocol("p4");
  const auto one = evaluateBatch(model, items, protocol, environment, 1);
  const auto two = evaluateBatch(model, items, protocol, environment, 2);
  ASSERT_EQ(one.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(withoutWallTime(evaluationResultJson(one[i])),
              withoutWallTime(evaluationResultJson(two[i])))
        << i;
  }
  // And the same as a single evaluation on this thread.
  const EvaluationResult single =
      evaluateInSimulation(model, items[2].candidate, protocol, environment, items[2].noise_seed);
  EXPECT_EQ(withoutWallTime(evaluationResultJson(single)),
            withoutWallTime(evaluationResultJson(two[2])));
}

INSTANTIATE_TEST_SUITE_P(Setups, BatchEvaluatorOnEachEngine,
                         ::testing::ValuesIn(test::builtPhysicsSetups()),
                         test::physicsSetupTestName);

}  // namespace
}  // namespace dyret
