// Slow campaign tests through the real dyret-cli: kill -9 of a running campaign, and the P3
// quick preset on the simulated robot.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/cli_runner.h"
#include "tests/support/run_outcome.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

// kill -9 of a campaign at several moments: running it again ends exactly as an uninterrupted
// campaign.
TEST(CliCampaign, AKilledCampaignRunAgainEndsAsAnUninterruptedOne) {
  const auto dir = test::scratchDir("cli-campaign-kill");
  // Bigger runs: about a second each.
  std::ofstream(dir / "base.yaml")
      << "format: dyret-experiment/1\nproblem: zdt1\npopulation: 40\ngenerations: 60\nseed: 1\n";
  std::ofstream(dir / "sweep.yaml") << "format: dyret-campaign/1\nbase: base.yaml\n"
                                    << "grid:\n  genes: [3, 12]\n  seed: [1, 2]\n";
  const auto sweep = dir / "sweep.yaml";
  ASSERT_EQ(cli("campaign " + sweep.string() + " --out " + (dir / "whole").string()).exit_code, 0);
  const std::vector<std::string> runs = {"genes-3_seed-1", "genes-3_seed-2", "genes-12_seed-1",
                                         "genes-12_seed-2"};
  int killed = 0;
  for (int delay_ms : {300, 1500}) {
    const auto out = dir / ("killed-" + std::to_string(delay_ms));
    const pid_t pid = test::spawnCli(
        {"campaign", sweep.string(), "--out", out.string(), "--jobs", "2"}, dir / "log");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    killed += WIFSIGNALED(status) ? 1 : 0;
    const CliRun again = cli("campaign " + sweep.string() + " --out " + out.string());
    ASSERT_EQ(again.exit_code, 0) << again.err;
    for (const auto& run : runs) {
      EXPECT_EQ(test::runOutcome(out / "runs" / (run + ".db")),
                test::runOutcome(dir / "whole/runs" / (run + ".db")))
          << run << ", killed after " << delay_ms << " ms";
    }
  }
  EXPECT_GE(killed, 1);
}

// The P3 quick preset on the simulated robot: the report compares the voltages' morphologies
// and controllers.
TEST(CliCampaign, TheP3QuickPresetRunsAndItsReportComparesTheVoltages) {
  const auto dir = test::scratchDir("cli-campaign-p3");
  const auto preset = test::resources() / "campaigns/p3-quick.yaml";
  const CliRun run =
      cli("campaign " + preset.string() + " --out " + (dir / "p3").string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CliRun report = cli("campaign report " + (dir / "p3").string() + " --json");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const auto json = nlohmann::json::parse(report.out);
  ASSERT_EQ(json["groups"].size(), 2U);
  EXPECT_EQ(json["groups"][0]["name"], "voltage=14.8");
  const double used = json["groups"][0]["length_used_percent"]["median"].get<double>();
  EXPECT_GE(used, 0.0);
  EXPECT_LE(used, 100.0);
  const auto& d = json["comparisons"][0]["discriminants"];
  EXPECT_EQ(d["morphology"]["weights"].size(), 2U);  // femur and tibia
  EXPECT_EQ(d["control"]["weights"].size(), 8U);
  EXPECT_EQ(json["comparisons"][0]["tests"][0]["name"], "speed");
  // Then two individuals of the 14.8 V runs walked 3 times at both voltages.
  ASSERT_EQ(json["reevaluations"].size(), 1U);
  const auto& r = json["reevaluations"][0];
  EXPECT_EQ(r["group"], "voltage=14.8");
  EXPECT_EQ(r["walks_missing"], 0);
  ASSERT_EQ(r["individuals"].size(), 2U);
  EXPECT_EQ(r["individuals"][0]["samples"]["12V"]["speed"].size(), 3U);
  EXPECT_EQ(r["tests"].size(), 4U);  // 2 individuals x 2 objectives, 14.8 V against 12 V
}

}  // namespace
}  // namespace dyret
