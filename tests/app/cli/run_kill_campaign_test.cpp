// The kill campaign: real dyret-cli runs ended at each of the store's write points and by
// signals at random moments, resumed (also after being killed again while resuming), each
// ending as the uninterrupted run, bit for bit, with no evaluation lost or doubled.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine/store/crash_points.h"
#include "tests/support/cli_runner.h"
#include "tests/support/experiment_file.h"
#include "tests/support/run_report_json.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

using test::writeConfig;

/// dyret-cli with the store's crash point set (DYRET_STORE_CRASH_AT) for this call only.
CliRun cliCrashingAt(const std::string& point, const std::string& args) {
  setenv("DYRET_STORE_CRASH_AT", point.c_str(), 1);
  const CliRun run = cli(args);
  unsetenv("DYRET_STORE_CRASH_AT");
  return run;
}

/// Resumes until the run ends (a resume that was itself stopped is resumed again).
void resumeToTheEnd(const std::filesystem::path& run, const std::string& context) {
  for (int tries = 0; tries < 5; ++tries) {
    const CliRun resumed = cli("resume " + run.string());
    ASSERT_EQ(resumed.exit_code, 0) << context << ": " << resumed.err;
    if (resumed.out.find("\"finished\": true") != std::string::npos) {
      return;
    }
  }
  ADD_FAILURE() << context << ": did not finish";
}

void removeRun(const std::filesystem::path& run) {
  for (const auto& entry : std::filesystem::directory_iterator(run.parent_path())) {
    if (entry.path().filename().string().find(run.filename().string()) != std::string::npos) {
      std::filesystem::remove(entry.path());
    }
  }
}

// Before and after each commit of a run: the process ends there (as kill -9 would), the
// run is resumed (and in a second round the resume is ended at its own first writes too).
TEST(KillCampaign, EveryWritePointOfAZdtRun) {
  const auto dir = test::scratchDir("kill-writes");
  const auto config = writeConfig(dir, "z.yaml",
                                  "problem: zdt1\npopulation: 6\ngenerations: 4\nseed: 5\n"
                                  "reference: [11, 11]\n");
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "whole.db").string()).exit_code, 0);
  const std::string expected = test::wholeReport(dir / "whole.db");
  const auto run = dir / "run.db";
  int crashes = 0;
  for (const std::string variant : {"", ":after"}) {
    for (int n = 1; n < 200; ++n) {
      const std::string context = "crash at write " + std::to_string(n) + variant;
      removeRun(run);
      const CliRun evolve =
          cliCrashingAt(std::to_string(n) + variant, "evolve " + config.string() + " --out " + run.string());
      if (evolve.exit_code == 0) {
        break;  // past the run's last write
      }
      ASSERT_EQ(evolve.exit_code, kCrashPointExitCode) << context << ": " << evolve.err;
      ++crashes;
      if (!std::filesystem::exists(run)) {
        // Ended while the file was being created: there is no run, and evolve starts afresh.
        EXPECT_EQ(n, 1) << context;
        ASSERT_EQ(cli("evolve " + config.string() + " --out " + run.string()).exit_code, 0)
            << context;
      } else {
        // And the resume is ended at its own first writes, once each.
        for (int m = 1; m <= 3 && n % 4 == 0; ++m) {
          const CliRun resumed = cliCrashingAt(std::to_string(m), "resume " + run.string());
          EXPECT_TRUE(resumed.exit_code == kCrashPointExitCode || resumed.exit_code == 0)
              << context << ", resume crash at " << m << ": " << resumed.err;
        }
        resumeToTheEnd(run, context);
      }
      EXPECT_EQ(test::wholeReport(run), expected) << context;
    }
  }
  EXPECT_GE(crashes, 40);  // 24 evaluations, the creation and the events, before and after
}

struct Kill {
  int signal;
  int delay_ms;
};

/// Random moments (seeded) in [0, span_ms), with SIGKILL, SIGTERM and SIGINT in turn.
std::vector<Kill> randomKills(int count, int span_ms, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> moment(0, span_ms - 1);
  std::vector<Kill> kills;
  const int signals[] = {SIGKILL, SIGTERM, SIGINT};
  for (int i = 0; i < count; ++i) {
    kills.push_back({signals[i % 3], moment(random)});
  }
  return kills;
}

/// Starts `args`, sends the kill after its delay, waits for it.
void killAt(const std::vector<std::string>& args, const Kill& kill, const std::filesystem::path& log) {
  const pid_t pid = test::spawnCli(args, log);
  std::this_thread::sleep_for(std::chrono::milliseconds(kill.delay_ms));
  ::kill(pid, kill.signal);
  int status = 0;
  waitpid(pid, &status, 0);
}

int wallMs(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::steady_clock::now() - start)
                              .count());
}

void randomKillsOf(const std::filesystem::path& dir, const std::filesystem::path& config,
                   int kills, std::uint32_t seed, const std::string& threads) {
  int span_ms = 0;
  span_ms = wallMs([&] {
    ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "whole.db").string()).exit_code,
              0);
  });
  const std::string expected = test::wholeReport(dir / "whole.db");
  int cut_short = 0;  // kills that left an unfinished run (the others came too early or late)
  // The killed runs may use more threads than the reference: they end sooner.
  span_ms /= std::stoi(threads);
  for (const Kill& kill : randomKills(kills, std::max(span_ms, 50), seed)) {
    const std::string context = "signal " + std::to_string(kill.signal) + " after " +
                                std::to_string(kill.delay_ms) + " ms";
    const auto run = dir / "run.db";
    removeRun(run);
    killAt({"evolve", config.string(), "--out", run.string(), "--threads", threads}, kill,
           dir / "log");
    if (!std::filesystem::exists(run)) {
      ASSERT_EQ(cli("evolve " + config.string() + " --out " + run.string()).exit_code, 0) << context;
    } else {
      const CliRun report = cli("report " + run.string() + " --json");
      cut_short += report.exit_code == 0 && !nlohmann::json::parse(report.out)["finished"].get<bool>();
      // Killed once more while resuming, half way through what is left.
      killAt({"resume", run.string()}, {SIGKILL, kill.delay_ms / 2}, dir / "log");
      resumeToTheEnd(run, context);
    }
    EXPECT_EQ(test::wholeReport(run), expected) << context;
  }
  EXPECT_GE(cut_short, kills / 3);  // most kills land mid-run; how many depends on the load
}

TEST(KillCampaign, SignalsAtRandomMomentsOfAZdtRun) {
  const auto dir = test::scratchDir("kill-random-zdt");
  const auto config = writeConfig(dir, "z.yaml",
                                  "problem: zdt1\npopulation: 30\ngenerations: 30\nseed: 9\n"
                                  "reference: [11, 11]\n");
  randomKillsOf(dir, config, 24, 1234, "1");
}

TEST(KillCampaign, SignalsAtRandomMomentsOfADyretRun) {
  const auto dir = test::scratchDir("kill-random-dyret");
  const auto config =
      writeConfig(dir, "d.yaml",
                  "problem: dyret\nprotocol: p4\npopulation: 4\ngenerations: 2\nseed: 7\n");
  randomKillsOf(dir, config, 6, 99, "2");  // killed runs on 2 threads, the reference on 1
}

}  // namespace
}  // namespace dyret
