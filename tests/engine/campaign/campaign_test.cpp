// Campaign folders, running and resuming them, their status and report, on a test problem
// (instant evaluations).
#include <gtest/gtest.h>

#include <fstream>

#include "engine/campaign/campaign_plots.h"
#include "engine/campaign/campaign_report.h"
#include "engine/campaign/campaign_runner.h"
#include "engine/campaign/campaign_status.h"
#include "engine/core/error.h"
#include "engine/store/run_report_builder.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

constexpr const char* kBase =
    "format: dyret-experiment/1\nproblem: zdt1\npopulation: 8\ngenerations: 6\nseed: 1\n";
constexpr const char* kCampaign =
    "format: dyret-campaign/1\nname: zdt\nbase: base.yaml\n"
    "grid:\n  genes: [3, 30]\n  seed: [1, 2, 3]\nbudgets: [16, 48]\n";

/// A campaign file and its base in a fresh folder; returns the campaign file.
std::filesystem::path writeCampaign(const std::string& name,
                                    const std::string& campaign = kCampaign,
                                    const std::string& base = kBase) {
  const auto dir = test::scratchDir("campaign-" + name);
  std::ofstream(dir / "base.yaml") << base;
  std::ofstream(dir / "sweep.yaml") << campaign;
  return dir / "sweep.yaml";
}

/// Every evaluation of every run: objectives and genes, in order.
std::vector<std::vector<double>> everyEvaluation(const CampaignFolder& folder) {
  std::vector<std::vector<double>> out;
  for (const auto& run : folder.plan.runs) {
    const RunReport report = buildRunReport(*RunStore::open(folder.runPath(run), RunAccess::kRead));
    EXPECT_TRUE(report.finished) << run.name;
    for (const auto& e : report.evaluations) {
      std::vector<double> row = e.objectives;
      row.insert(row.end(), e.genes.begin(), e.genes.end());
      out.push_back(row);
    }
  }
  return out;
}

TEST(Campaign, RunsEveryGridPointAndTheJobCountChangesNothing) {
  const auto file = writeCampaign("jobs");
  const CampaignFolder one = prepareCampaignFolder(file, file.parent_path() / "one");
  const CampaignFolder three = prepareCampaignFolder(file, file.parent_path() / "three");
  CampaignRunOptions options;
  const CampaignOutcome a = runCampaign(one, options);
  options.jobs = 3;
  options.threads_per_run = 2;
  const CampaignOutcome b = runCampaign(three, options);
  EXPECT_EQ(a.finished, 6);
  EXPECT_EQ(b.finished, 6);
  EXPECT_TRUE(a.failures.empty());
  const auto runs = everyEvaluation(one);
  EXPECT_EQ(runs.size(), 6U * 48U);
  EXPECT_EQ(runs, everyEvaluation(three));
}

TEST(Campaign, AStoppedCampaignResumesWhereItStoppedToTheSameRuns) {
  const auto file = writeCampaign("resume");
  const CampaignFolder whole = prepareCampaignFolder(file, file.parent_path() / "whole");
  runCampaign(whole, {});

  const auto dir = file.parent_path() / "stopped";
  std::atomic<bool> stop{false};
  CampaignRunOptions options;
  options.stop = &stop;
  // Stop inside the third run, after its first generation.
  options.on_event = [&stop](const CampaignEvent& e) {
    if (e.kind == CampaignEvent::Kind::kProgress && e.runs_finished == 2 &&
        e.evaluations >= 2 * 48 + 8) {
      stop = true;
    }
  };
  const CampaignOutcome stopped = runCampaign(prepareCampaignFolder(file, dir), options);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_EQ(stopped.finished, 2);
  const auto status = campaignStatus(openCampaignFolder(dir));
  EXPECT_EQ(status[0].state, CampaignRunStatus::State::kFinished);
  EXPECT_EQ(status[2].state, CampaignRunStatus::State::kUnfinished);
  EXPECT_GT(status[2].evaluations, 0);
  EXPECT_LT(status[2].evaluations, 48);
  EXPECT_EQ(status[3].state, CampaignRunStatus::State::kNotStarted);
  EXPECT_EQ(status[3].evaluations_planned, 48);

  std::vector<CampaignEvent::Kind> kinds;
  CampaignRunOptions again;
  again.on_event = [&kinds](const CampaignEvent& e) {
    if (e.kind != CampaignEvent::Kind::kProgress)
      kinds.push_back(e.kind);
  };
  const CampaignOutcome rest = runCampaign(prepareCampaignFolder(file, dir), again);
  EXPECT_FALSE(rest.stopped);
  EXPECT_EQ(rest.finished, 6);
  using Kind = CampaignEvent::Kind;
  ASSERT_GE(kinds.size(), 4U);
  EXPECT_EQ(kinds[0], Kind::kAlreadyFinished);
  EXPECT_EQ(kinds[1], Kind::kAlreadyFinished);
  EXPECT_EQ(kinds[2], Kind::kResumed);
  EXPECT_EQ(kinds[3], Kind::kFinished);
  EXPECT_EQ(everyEvaluation(openCampaignFolder(dir)), everyEvaluation(whole));
}

TEST(Campaign, AFolderStaysTheCampaignItWasMadeFor) {
  const auto file = writeCampaign("folder");
  const auto dir = file.parent_path() / "out";
  prepareCampaignFolder(file, dir);
  EXPECT_NO_THROW(prepareCampaignFolder(file, dir));  // the same campaign again: resumed
  std::ofstream(file, std::ios::app) << "replicate: seed\n";
  EXPECT_THROW(prepareCampaignFolder(file, dir), ConfigError);
  const auto other =
      writeCampaign("folder-base", kCampaign, std::string(kBase) + "reference: [1.5, 1.5]\n");
  std::filesystem::copy_file(other.parent_path() / "base.yaml", file.parent_path() / "base.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(file) << kCampaign;
  try {
    prepareCampaignFolder(file, dir);
    FAIL() << "a changed base experiment was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("base.yaml"), std::string::npos) << e.what();
  }
  const auto busy = file.parent_path() / "busy";
  std::filesystem::create_directories(busy);
  std::ofstream(busy / "notes.txt") << "mine";
  EXPECT_THROW(prepareCampaignFolder(file, busy), ConfigError);
  EXPECT_THROW(openCampaignFolder(busy), ConfigError);
  EXPECT_THROW(openCampaignFolder(file.parent_path() / "none"), ConfigError);
}

TEST(Campaign, ADamagedRunFileFailsThatRunAndTheOthersGoOn) {
  const auto file = writeCampaign("damaged");
  const CampaignFolder folder = prepareCampaignFolder(file, file.parent_path() / "out");
  std::ofstream(folder.runPath(folder.plan.runs[1])) << "not a run file";
  CampaignRunOptions options;
  options.jobs = 2;
  const CampaignOutcome outcome = runCampaign(folder, options);
  EXPECT_EQ(outcome.finished, 5);
  ASSERT_EQ(outcome.failures.size(), 1U);
  EXPECT_NE(outcome.failures[0].find(folder.plan.runs[1].name), std::string::npos);
  const auto status = campaignStatus(folder);
  EXPECT_EQ(status[1].state, CampaignRunStatus::State::kUnreadable);
  EXPECT_FALSE(status[1].problem.empty());
  EXPECT_EQ(status[0].state, CampaignRunStatus::State::kFinished);
}

TEST(CampaignReport, QuartilesInterpolateBetweenOrderStatistics) {
  const Quartiles q = quartilesOf({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(q.q25, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q75, 3.25);
  EXPECT_EQ(q.n, 4);
  EXPECT_DOUBLE_EQ(quartilesOf({5.0}).median, 5.0);
}

TEST(CampaignReport, AggregatesTheGroupsRunsRanksThemPerBudgetAndComparesThem) {
  const auto file = writeCampaign("report");
  const CampaignFolder folder = prepareCampaignFolder(file, file.parent_path() / "out");
  runCampaign(folder, {});
  const CampaignReport report = buildCampaignReport(folder);
  ASSERT_EQ(report.groups.size(), 2U);
  const CampaignGroup& small = report.groups[0];
  EXPECT_EQ(small.name, "genes=3");
  EXPECT_EQ(small.runs_finished, 3);
  // The band's last point is the median of the runs' final hypervolumes.
  std::vector<double> finals;
  for (int seed = 0; seed < 3; ++seed) {
    finals.push_back(
        buildRunReport(*RunStore::open(folder.runPath(folder.plan.runs[seed]), RunAccess::kRead))
            .final_hypervolume);
  }
  ASSERT_EQ(small.hypervolume.evaluations.size(), 6U);
  EXPECT_EQ(small.hypervolume.evaluations.front(), 8);
  EXPECT_EQ(small.hypervolume.evaluations.back(), 48);
  EXPECT_DOUBLE_EQ(small.hypervolume.median.back(), quartilesOf(finals).median);
  EXPECT_EQ(small.hypervolume.runs.back(), 3);
  ASSERT_TRUE(small.final_hypervolume);
  EXPECT_DOUBLE_EQ(small.final_hypervolume->median, quartilesOf(finals).median);
  for (std::size_t i = 0; i + 1 < small.hypervolume.median.size(); ++i) {
    EXPECT_LE(small.hypervolume.q25[i], small.hypervolume.median[i]);
    EXPECT_LE(small.hypervolume.median[i], small.hypervolume.q75[i]);
  }
  EXPECT_FALSE(small.length_used_percent);  // a test problem has no legs

  // Three genes are far easier than thirty: the small group is best at both budgets.
  ASSERT_EQ(report.budgets.size(), 2U);
  EXPECT_EQ(report.budgets[0].budget, 16);
  for (const auto& ranking : report.budgets) {
    ASSERT_EQ(ranking.groups.size(), 2U);
    EXPECT_EQ(ranking.groups[0].first, "genes=3");
    EXPECT_GE(ranking.groups[0].second.median, ranking.groups[1].second.median);
    EXPECT_TRUE(ranking.best_vs_next);
  }
  // Two groups: their final populations are compared without being named.
  ASSERT_EQ(report.comparisons.size(), 1U);
  const GroupComparison& c = report.comparisons[0];
  EXPECT_EQ(c.values.values.front().a.size(), 3U * 8U);
  ASSERT_EQ(c.discriminants.size(), 1U);
  EXPECT_EQ(c.discriminants[0].first, "all");
  EXPECT_EQ(c.discriminants[0].second.names, (std::vector<std::string>{"x1", "x2", "x3"}));

  const auto plots = campaignPlotsSvg(report);
  ASSERT_EQ(plots.size(), 3U);
  EXPECT_EQ(plots[0].first, "hypervolume");
  EXPECT_NE(plots[0].second.find("genes=30"), std::string::npos);
  EXPECT_NE(plots[0].second.find("evaluations"), std::string::npos);
  EXPECT_EQ(plots[1].first, "budgets");
  EXPECT_EQ(plots[2].first, "discriminant-1-all");
}

TEST(CampaignReport, SaysWhatItCannotReport) {
  const auto file = writeCampaign(
      "notes",
      "format: dyret-campaign/1\nbase: base.yaml\n"
      "grid:\n  objectives:\n    - {name: one, problem: dtlz2, objectives: ~}\n"
      "    - {name: two, problem: zdt1}\n    - {name: three, problem: zdt2}\n  seed: [1]\n");
  const CampaignFolder folder = prepareCampaignFolder(file, file.parent_path() / "out");
  EXPECT_EQ(buildCampaignReport(folder).notes,
            (std::vector<std::string>{"no run has started yet"}));
  runCampaign(folder, {});
  const CampaignReport report = buildCampaignReport(folder);
  EXPECT_TRUE(report.budgets.empty());  // dtlz2 has three objectives, zdt two
  ASSERT_EQ(report.notes.size(), 2U);
  EXPECT_NE(report.notes[0].find("different objectives"), std::string::npos);
  EXPECT_NE(report.notes[1].find("compare:"), std::string::npos);
}

}  // namespace
}  // namespace dyret
