// Memory over many evaluations (slow: 330 walks).
#include <gtest/gtest.h>

#include "engine/core/process_memory.h"
#include "engine/eval/evaluation.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::labCarpet;
using test::preset;

// Fresh worlds must not leak: after a warm-up, resident memory grows less than 5 %.
TEST(Evaluation, RepeatedEvaluationsDoNotLeak) {
  const Candidate c = preset("p2-base");
  const EvaluationProtocol short_walk{"short", 1000.0, 0.5, false, false, 0.0, 0.6};
  for (int i = 0; i < 30; ++i) {
    evaluateInSimulation(dyretModel(), c, short_walk, labCarpet(), i);
  }
  const std::size_t warm = residentMemoryBytes();
  for (int i = 0; i < 300; ++i) {
    evaluateInSimulation(dyretModel(), c, short_walk, labCarpet(), i);
  }
  const std::size_t after = residentMemoryBytes();
  ASSERT_GT(warm, 0U);
  EXPECT_LT((double(after) - double(warm)) / double(warm), 0.05) << warm << " -> " << after;
}

}  // namespace
}  // namespace dyret
