// Re-evaluating an individual of a run: every sample is recorded with all the measurements a
// DyRET backend reports, and the same request gives the same samples. A run made with a
// calibration keeps it: its resume and its re-evaluations walk the calibrated robot.
#include "engine/store/reevaluation.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/io/surface_file.h"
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

TEST(Reevaluation, ARunKeepsItsCalibrationForResumeAndReevaluation) {
  const auto dir = test::scratchDir("reevaluation-calibrated");
  const std::string text =
      "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 2\ngenerations: 1\n"
      "surface: lab-carpet\n";
  ExperimentConfig config = parseExperimentConfig(text, "t");
  Calibration slippery;
  slippery.robot = config.robot.name;
  slippery.surfaces["lab-carpet"].friction = 0.2;
  slippery.servo_backlash_rad = 0.01;
  config.calibration = slippery;
  {
    auto session = startRun(dir / "r.db", config, text, true);
    session->run->run();
  }
  const auto store = RunStore::open(dir / "r.db", RunAccess::kAnnotate);
  // The manifest keeps the values, so the file it came from may change or go.
  ASSERT_TRUE(runConfig(*store).calibration.has_value());
  EXPECT_EQ(*runConfig(*store).calibration, slippery);
  ReevaluationRequest request;
  request.individual = 1;
  request.times = 1;
  const Reevaluation calibrated = reevaluate(*store, request);
  EXPECT_EQ(calibrated.environment.surface.friction, 0.2);
  EXPECT_EQ(calibrated.environment.sim.servo_backlash_rad, 0.01);
  // On another surface only the simulation part applies; the calibration is per surface.
  request.surface = resolveSurface("concrete");
  EXPECT_EQ(reevaluate(*store, request).environment.surface.friction,
            resolveSurface("concrete").friction);
  request.surface.reset();
  // An explicit calibration replaces the run's.
  Calibration grippy;
  grippy.robot = config.robot.name;
  grippy.surfaces["lab-carpet"].friction = 1.5;
  request.calibration = grippy;
  const Reevaluation replaced = reevaluate(*store, request);
  EXPECT_EQ(replaced.environment.surface.friction, 1.5);
  EXPECT_EQ(replaced.environment.sim.servo_backlash_rad, 0.0);
  // One fitted on another robot is refused.
  request.calibration->robot = "another-robot";
  EXPECT_THROW(reevaluate(*store, request), ConfigError);
}

TEST(Reevaluation, ARunWithoutACalibrationHasNone) {
  const auto dir = test::scratchDir("reevaluation-uncalibrated");
  const std::string text =
      "format: dyret-experiment/1\nproblem: zdt1\npopulation: 4\ngenerations: 1\n";
  {
    auto session = startRun(dir / "r.db", parseExperimentConfig(text, "t"), text, true);
    session->run->run();
  }
  EXPECT_FALSE(runConfig(*RunStore::open(dir / "r.db", RunAccess::kRead)).calibration);
}

}  // namespace
}  // namespace dyret
