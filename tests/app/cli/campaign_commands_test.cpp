// campaign, campaign status and campaign report through the real dyret-cli (a killed campaign
// and a preset on the simulated robot are in campaign_commands_slow_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/run_outcome.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;
using test::slurp;

/// A zdt1 campaign (2 groups x 2 seeds) and its base in `dir`; returns the campaign file.
std::filesystem::path writeZdtCampaign(const std::filesystem::path& dir, int generations = 4) {
  std::ofstream(dir / "base.yaml") << "format: dyret-experiment/1\nproblem: zdt1\npopulation: 8\n"
                                   << "generations: " << generations << "\nseed: 1\n";
  std::ofstream(dir / "sweep.yaml")
      << "format: dyret-campaign/1\nname: zdt\nbase: base.yaml\n"
      << "grid:\n  genes: [3, 12]\n  seed: [1, 2]\nbudgets: [8, 16]\n";
  return dir / "sweep.yaml";
}

TEST(CliCampaign, RunsReportsStatusAndPlots) {
  const auto dir = test::scratchDir("cli-campaign");
  const auto sweep = writeZdtCampaign(dir);
  const auto out = dir / "out";
  const CliRun run = cli("campaign " + sweep.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["runs"], 4);
  EXPECT_EQ(summary["finished"], 4);
  EXPECT_NE(run.err.find("finished genes-12_seed-2"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("4/4 runs  128/128 evaluations"), std::string::npos) << run.err;

  const CliRun status = cli("campaign status " + out.string() + " --json");
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const auto runs = nlohmann::json::parse(status.out)["runs"];
  ASSERT_EQ(runs.size(), 4U);
  EXPECT_EQ(runs[0]["name"], "genes-3_seed-1");
  EXPECT_EQ(runs[0]["state"], "finished");
  EXPECT_EQ(runs[3]["evaluations"], 32);
  const CliRun table = cli("campaign status " + out.string());
  EXPECT_NE(table.out.find("4 of 4 runs finished, 128 of 128 evaluations"), std::string::npos)
      << table.out;

  const auto plots = dir / "plots";
  const CliRun report = cli("campaign report " + out.string() + " --json --plot " + plots.string());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const auto json = nlohmann::json::parse(report.out);
  ASSERT_EQ(json["groups"].size(), 2U);
  EXPECT_EQ(json["groups"][1]["name"], "genes=12");
  EXPECT_EQ(json["groups"][0]["hypervolume"]["evaluations"].size(), 4U);
  EXPECT_EQ(json["budgets"].size(), 2U);
  EXPECT_EQ(json["comparisons"][0]["discriminants"]["all"]["weights"].size(), 3U);
  for (const char* name : {"hypervolume", "budgets", "discriminant-1-all"}) {
    EXPECT_NE(slurp(plots / (std::string(name) + ".svg")).find("<svg"), std::string::npos) << name;
    EXPECT_EQ(slurp(plots / (std::string(name) + ".png")).substr(1, 3), "PNG") << name;
  }
  const CliRun text = cli("campaign report " + out.string());
  EXPECT_NE(text.out.find("best group per evaluation budget"), std::string::npos) << text.out;

  // Run again: nothing left to do, nothing changed.
  const std::string before = test::runOutcome(out / "runs/genes-3_seed-1.db");
  const CliRun again = cli("campaign " + sweep.string() + " --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("finished before genes-3_seed-1"), std::string::npos) << again.err;
  EXPECT_EQ(test::runOutcome(out / "runs/genes-3_seed-1.db"), before);
}

TEST(CliCampaign, BadInputIsRefusedWithExitCodeTwoAndNothingWritten) {
  const auto dir = test::scratchDir("cli-campaign-bad");
  const auto sweep = writeZdtCampaign(dir);
  std::ofstream(dir / "bad.yaml") << "format: dyret-campaign/1\nbase: base.yaml\n"
                                  << "grid:\n  genes: [3, -1]\n";
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"campaign", "--out"},
      {"campaign " + sweep.string(), "--out"},
      {"campaign " + (dir / "missing.yaml").string() + " --out " + (dir / "o1").string(),
       "missing.yaml"},
      {"campaign " + (dir / "bad.yaml").string() + " --out " + (dir / "o2").string(),
       "run genes--1"},
      {"campaign " + sweep.string() + " --out " + (dir / "o3").string() + " --jobs 0", "--jobs"},
      {"campaign " + sweep.string() + " --out " + (dir / "o4").string() + " --threads 999",
       "--threads"},
      {"campaign status " + (dir / "nowhere").string(), "no such campaign folder"},
      {"campaign status " + dir.string(), "not a campaign folder"},
      {"campaign report " + dir.string(), "not a campaign folder"},
      {"campaign report", "dir"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << "\n" << run.err;
  }
  for (const char* made : {"o1", "o2", "o3", "o4"}) {
    EXPECT_FALSE(std::filesystem::exists(dir / made)) << made;
  }

  // A folder holding something else is not touched.
  std::filesystem::create_directories(dir / "mine");
  std::ofstream(dir / "mine/notes.txt") << "keep";
  const CliRun busy = cli("campaign " + sweep.string() + " --out " + (dir / "mine").string());
  EXPECT_EQ(busy.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "mine/runs"));

  // A damaged run file fails that run only, named, with exit code 2.
  const auto out = dir / "out";
  ASSERT_EQ(cli("campaign " + sweep.string() + " --out " + out.string()).exit_code, 0);
  std::ofstream(out / "runs/genes-12_seed-1.db", std::ios::trunc) << "garbage";
  std::filesystem::remove(out / "runs/genes-12_seed-2.db");
  const CliRun damaged = cli("campaign " + sweep.string() + " --out " + out.string());
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find("genes-12_seed-1"), std::string::npos) << damaged.err;
  EXPECT_TRUE(std::filesystem::exists(out / "runs/genes-12_seed-2.db"));
  const CliRun status = cli("campaign status " + out.string());
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("unreadable"), std::string::npos) << status.out;
}

}  // namespace
}  // namespace dyret
