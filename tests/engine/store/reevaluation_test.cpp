// Re-evaluating an individual of a run: every sample is recorded with all the measurements a
// DyRET backend reports, and the same request gives the same samples.
#include "engine/store/reevaluation.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_session.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(Reevaluation, RecordsEverySampleWithEveryMeasurement) {
  const auto dir = test::scratchDir("reevaluation");
  const std::string text =
      "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 2\ngenerations: 1\n";
  {
    auto session = startRun(dir / "r.db", parseExperimentConfig(text, "t"), text, true);
    session->run->run();
  }
  const auto store = RunStore::open(dir / "r.db", RunAccess::kAnnotate);
  ReevaluationRequest request;
  request.individual = 1;
  request.times = 2;
  request.voltage_v = 12.0;
  const Reevaluation first = reevaluate(*store, request);
  ASSERT_EQ(first.outcomes.size(), 2U);
  EXPECT_EQ(first.environment.voltage_v, 12.0);
  EXPECT_EQ(first.protocol, "p4");
  for (const char* key : {"speed_m_per_min", "stability", "distance_m", "duration_s", "energy_j",
                          "max_tilt_rad"}) {
    EXPECT_TRUE(first.outcomes[0].measurements.count(key)) << key;
  }
  int recorded = 0;
  for (const StoredEvaluation& e : store->evaluations()) {
    if (e.kind == EvaluationKind::kReevaluation) {
      ++recorded;
      EXPECT_EQ(e.individual_id, 1);
      EXPECT_EQ(e.measurements.size(), first.outcomes[0].measurements.size());
    }
  }
  EXPECT_EQ(recorded, 2);
  // The same request gives the same samples (seeds from the individual and the sample's index).
  EXPECT_EQ(reevaluate(*store, request).samples(), first.samples());

  request.individual = 99;
  EXPECT_THROW(reevaluate(*store, request), ConfigError);
  request.individual = 1;
  request.voltage_v = 20.0;
  EXPECT_THROW(reevaluate(*store, request), ConfigError);
}

}  // namespace
}  // namespace dyret
