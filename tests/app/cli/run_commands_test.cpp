// evolve, report, export, reevaluate and compare through the real dyret-cli (the slow whole-run
// and kill tests are in run_commands_slow_test.cpp and run_kill_campaign_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/experiment_file.h"
#include "tests/support/run_outcome.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;
using test::slurp;

using test::writeConfig;

TEST(CliRuns, EvolveReportAndRefuseToOverwrite) {
  const auto dir = test::scratchDir("cli-evolve");
  const auto config = writeConfig(
      dir, "zdt.yaml", "problem: zdt1\npopulation: 20\ngenerations: 10\nreference: [11, 11]\n");
  const CliRun run = cli("evolve " + config.string() + " --out " + (dir / "z.db").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_TRUE(summary["finished"].get<bool>());
  EXPECT_EQ(summary["evaluations"], 200);
  EXPECT_NE(run.err.find("200/200 evaluations"), std::string::npos);
  const CliRun report = cli("report " + (dir / "z.db").string() + " --json");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const auto json = nlohmann::json::parse(report.out);
  ASSERT_EQ(json["generations"].size(), 10U);
  const auto& g0 = json["generations"][0];
  for (const char* key : {"index", "evaluations", "hypervolume", "population"}) {
    EXPECT_TRUE(g0.contains(key)) << key;
  }
  EXPECT_TRUE(g0["population"][0]["objectives"].contains("f1"));
  EXPECT_GT(json["final_hypervolume"].get<double>(), 0.0);
  // Plots.
  EXPECT_EQ(
      cli("report " + (dir / "z.db").string() + " --plot " + (dir / "z.svg").string()).exit_code,
      0);
  EXPECT_NE(slurp(dir / "z.svg").find("<svg"), std::string::npos);
  // PNG from the same SVG, drawn without any GUI library (librsvg, loaded for it).
  const CliRun png = cli("report " + (dir / "z.db").string() + " --plot " + (dir / "z.png").string());
  EXPECT_EQ(png.exit_code, 0) << png.err;
  EXPECT_EQ(slurp(dir / "z.png").substr(1, 3), "PNG");
  // Same seed, same run; an existing file is refused.
  const CliRun again = cli("evolve " + config.string() + " --out " + (dir / "z.db").string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "z2.db").string() + " --threads 2")
                .exit_code,
            0);
  EXPECT_EQ(test::runOutcome(dir / "z.db"), test::runOutcome(dir / "z2.db"));
}

TEST(CliRuns, BadInputExitsTwo) {
  const auto dir = test::scratchDir("cli-run-bad");
  const auto bad = writeConfig(dir, "bad.yaml", "population: lots\n");
  const auto good = writeConfig(dir, "good.yaml", "problem: zdt1\npopulation: 4\ngenerations: 2\n");
  std::ofstream(dir / "junk.db")
      << "not a database, just text, and long enough to look like a file";
  const struct {
    std::string args;
    const char* reason;
  } cases[] = {
      {"evolve " + bad.string() + " --out " + (dir / "x.db").string(), "bad.yaml:2: population"},
      {"evolve /nonexistent.yaml --out " + (dir / "x.db").string(), "no such file"},
      {"evolve " + good.string() + " --out /nonexistent/dir/x.db",
       "/nonexistent/dir/x.db: cannot create the run file"},
      {"resume " + (dir / "junk.db").string(), "junk.db"},
      {"report /nonexistent.db", "no such run file"},
      {"report " + (dir / "junk.db").string() + " --plot x.gif", "junk.db"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args << ": " << run.err;
  }
  // The junk file was not touched.
  EXPECT_NE(slurp(dir / "junk.db").find("not a database"), std::string::npos);
}

TEST(CliRuns, ExportReevaluateAndCompare) {
  const auto dir = test::scratchDir("cli-export");
  const auto config = writeConfig(
      dir, "tiny.yaml",
      "problem: dyret\nprotocol: p4\npopulation: 4\ngenerations: 2\nseed: 2\nthreads: 2\n");
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "a.db").string()).exit_code, 0);
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "b.db").string() + " --seed 3")
                .exit_code,
            0);
  const auto report =
      nlohmann::json::parse(cli("report " + (dir / "a.db").string() + " --json").out);
  const auto id = report["best"]["speed"]["id"].get<std::int64_t>();

  const CliRun exported = cli("export " + (dir / "a.db").string() + " --individual " +
                              std::to_string(id) + " --out " + (dir / "best.yaml").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const std::string gait = slurp(dir / "best.yaml");
  EXPECT_NE(gait.find("format: dyret-gait/1"), std::string::npos);
  EXPECT_NE(gait.find("individual: " + std::to_string(id)), std::string::npos) << gait;
  EXPECT_NE(gait.find("speed:"), std::string::npos) << gait;
  EXPECT_EQ(cli("gait show " + (dir / "best.yaml").string()).exit_code, 0);
  EXPECT_EQ(cli("export " + (dir / "a.db").string() + " --individual " + std::to_string(id) +
                " --out " + (dir / "best.ros.yaml").string() + " --to dyret-ros")
                .exit_code,
            0);
  EXPECT_NE(slurp(dir / "best.ros.yaml").find("gaitType: highLevelSplineGait"), std::string::npos);
  EXPECT_EQ(cli("export " + (dir / "a.db").string() + " --individual 999 --out x.yaml").exit_code,
            2);

  const CliRun again = cli("reevaluate " + (dir / "a.db").string() + " --individual " +
                           std::to_string(id) + " --times 3 --voltage 12");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("3 re-evaluations"), std::string::npos) << again.out;

  const CliRun compared =
      cli("compare " + (dir / "a.db").string() + " " + (dir / "b.db").string() + " --json");
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  const auto tests = nlohmann::json::parse(compared.out)["tests"];
  ASSERT_GE(tests.size(), 2U);
  EXPECT_EQ(tests[0]["name"], "speed");
  for (const auto& t : tests) {
    EXPECT_GE(t["p_holm"].get<double>(), t["p"].get<double>());
    EXPECT_LE(std::abs(t["cliffs_delta"].get<double>()), 1.0);
  }
}

}  // namespace
}  // namespace dyret
