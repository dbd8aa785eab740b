// A run's gaits walked in both physics engines: each individual's disagreement from walks with
// the same seeds in each, the walks kept in the run file as re-evaluations naming their engine.
#include "engine/store/engine_transfer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/core/error.h"
#include "engine/eval/cross_engine.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kFourInMujoco =
    "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 4\ngenerations: 1\n"
    "physics: mujoco\n";

/// A finished one-generation run of `text` in a scratch folder; returns its file.
std::filesystem::path finishedRun(const std::string& folder, const std::string& text) {
  const auto path = test::scratchDir(folder) / "r.db";
  auto session = startRun(path, parseExperimentConfig(text, "t"), text, true);
  session->run->run();
  return path;
}

TEST(EngineTransfer, TheFrontIsWalkedInBothEnginesAndKeptInTheRun) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto store = RunStore::open(finishedRun("engine-transfer", kFourInMujoco), RunAccess::kAnnotate);
  const std::size_t front = buildRunReport(*store).front.size();
  const TransferCheck check = checkTransfer(*store, false, 2, 0.1);
  EXPECT_EQ(check.run_engine, PhysicsEngine::kMujoco);
  EXPECT_EQ(check.other_engine, PhysicsEngine::kBullet);
  ASSERT_EQ(check.rows.size(), front);
  int flagged = 0;
  for (const TransferRow& row : check.rows) {
    EXPECT_EQ(row.disagreement,
              relativeDifference(row.speed_run_engine, row.speed_other_engine, 0.1));
    EXPECT_EQ(row.flagged, row.disagreement > 0.1);
    flagged += row.flagged;
  }
  EXPECT_EQ(check.flagged, flagged);
  // Two walks per individual and engine, kept with the individual.
  int recorded = 0;
  for (const StoredEvaluation& e : store->evaluations()) {
    recorded += e.kind == EvaluationKind::kReevaluation;
  }
  EXPECT_EQ(recorded, int(4 * front));
  const auto reevaluations = [&] {
    int n = 0;
    for (const StoredEvaluation& e : store->evaluations())
      n += e.kind == EvaluationKind::kReevaluation;
    return n;
  };
  // Asked again: the walks the run holds, none walked twice, the same figures.
  const TransferCheck again = checkTransfer(*store, false, 2, 0.1);
  EXPECT_EQ(reevaluations(), int(4 * front));
  ASSERT_EQ(again.rows.size(), check.rows.size());
  EXPECT_EQ(again.rows[0].speed_other_engine, check.rows[0].speed_other_engine);
  // Three walks: only the third of each is new.
  const TransferCheck three = checkTransfer(*store, false, 3, 0.1);
  EXPECT_EQ(reevaluations(), int(6 * front));
  // Every individual, on request.
  const TransferCheck every = checkTransfer(*store, true, 1, 0.1);
  EXPECT_EQ(every.rows.size(), 4U);
  EXPECT_FALSE(every.stopped);

  // What the plot colours by, read back without walking: the most walks held in both engines.
  const auto held = heldDisagreements(*store);
  EXPECT_EQ(held.size(), 4U);
  for (const TransferRow& row : three.rows)
    EXPECT_EQ(held.at(row.individual), row.disagreement) << row.individual;
  for (const TransferRow& row : every.rows) {
    const bool on_front = std::any_of(three.rows.begin(), three.rows.end(), [&](const auto& r) {
      return r.individual == row.individual;
    });
    if (!on_front) {
      EXPECT_EQ(held.at(row.individual), row.disagreement) << row.individual;
    }
  }
  EXPECT_EQ(reevaluations(), int(6 * front + 2 * (4 - front)));
}

TEST(EngineTransfer, TheProgressCanStopTheCheckAndWhatWasWalkedStays) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto store = RunStore::open(finishedRun("engine-transfer-stop", kFourInMujoco), RunAccess::kAnnotate);
  EXPECT_TRUE(heldDisagreements(*store).empty());
  std::vector<std::size_t> seen;
  const TransferCheck check = checkTransfer(
      *store, true, 1, 0.1, [&](const TransferRow&, std::size_t done, std::size_t total) {
        seen.push_back(done);
        EXPECT_EQ(total, 4U);
        return done < 2;
      });
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2}));
  EXPECT_TRUE(check.stopped);
  ASSERT_EQ(check.rows.size(), 2U);
  const auto held = heldDisagreements(*store);
  ASSERT_EQ(held.size(), 2U);
  EXPECT_EQ(held.at(check.rows[1].individual), check.rows[1].disagreement);
}

TEST(EngineTransfer, AnEvolutionThatWalksInBothEnginesHoldsEachIndividualsDisagreement) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto store = RunStore::open(
      finishedRun("engine-transfer-objective",
                  "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 4\n"
                  "generations: 1\nobjectives: [speed, engine_disagreement]\n"),
      RunAccess::kRead);
  const auto held = heldDisagreements(*store);
  std::size_t measured = 0;
  for (const StoredEvaluation& e : store->evaluations()) {
    if (e.told() && e.measurements.count("engine_disagreement") > 0) {
      ++measured;
      EXPECT_EQ(held.at(e.individual_id), e.objectives.at(1));
    }
  }
  EXPECT_GT(measured, 0U);  // an invalid gait walks in neither engine
  EXPECT_EQ(held.size(), measured);
}

TEST(EngineTransfer, ATestProblemsRunIsRefused) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto store = RunStore::open(
      finishedRun("engine-transfer-zdt",
                  "format: dyret-experiment/1\nproblem: zdt1\npopulation: 4\ngenerations: 1\n"),
      RunAccess::kAnnotate);
  EXPECT_THROW(checkTransfer(*store, false, 1, 0.1), ConfigError);
  EXPECT_TRUE(heldDisagreements(*store).empty());
}

}  // namespace
}  // namespace dyret
