// evolve and resume at full length through the real dyret-cli (slow: whole dyret runs).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/cli_runner.h"
#include "tests/support/experiment_file.h"
#include "tests/support/run_outcome.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

using test::writeConfig;

// kill -9 at several moments loses at most the evaluations in flight: resume ends exactly as an
// uninterrupted run with the same seed.
TEST(CliRuns, KilledRunsResumeToTheSameFinalPopulation) {
  const auto dir = test::scratchDir("cli-kill");
  const auto config = writeConfig(
      dir, "small.yaml",
      "problem: dyret\nprotocol: p4\npopulation: 4\ngenerations: 3\nseed: 7\nthreads: 1\n");
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "whole.db").string()).exit_code,
            0);
  const std::string expected = test::runOutcome(dir / "whole.db");
  int resumed_mid_run = 0;
  for (int delay_ms : {600, 1300, 2100}) {
    const auto run = dir / ("killed-" + std::to_string(delay_ms) + ".db");
    const pid_t pid =
        test::spawnCli({"evolve", config.string(), "--out", run.string()}, dir / "log");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const bool killed = WIFSIGNALED(status);
    const CliRun resumed = cli("resume " + run.string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    resumed_mid_run += killed ? 1 : 0;
    EXPECT_EQ(test::runOutcome(run), expected) << "killed after " << delay_ms << " ms";
  }
  EXPECT_GE(resumed_mid_run, 2);
}

// The thesis' P3 preset, 8 x 8 with 10 genes, end to end in simulation.
TEST(CliRuns, P3PresetRunsEndToEnd) {
  const auto dir = test::scratchDir("cli-p3");
  const auto preset = test::resources() / "experiments" / "p3-14v8.yaml";
  const CliRun run = cli("evolve " + preset.string() + " --out " + (dir / "p3.db").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json =
      nlohmann::json::parse(cli("report " + (dir / "p3.db").string() + " --json").out);
  EXPECT_EQ(json["generations"].size(), 8U);
  EXPECT_EQ(json["evaluations"], 64);
  EXPECT_FALSE(json["front"].empty());
  EXPECT_EQ(json["gene_names"].size(), 10U);
  EXPECT_GT(json["final_hypervolume"].get<double>(), 0.0);
}

}  // namespace
}  // namespace dyret
