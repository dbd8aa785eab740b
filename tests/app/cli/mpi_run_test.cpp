// evolve --mpi under a real mpirun: the run is the same, bit for bit, in one process and at 2 and
// 3 ranks; a job (an evolution or a campaign) killed with kill -9 of its launcher resumes (with
// --mpi or without) to the same bits; a single process asked for --mpi says how to start it.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "tests/support/cli_runner.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

/// mpirun as a batch system would start it here: root allowed (containers), more ranks than
/// cores, shared memory between the ranks (ob1: no probing for a network fabric).
std::string mpirun(int ranks) {
  return std::string("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
         DYRET_MPIEXEC +
         " --oversubscribe --mca pml ob1 --mca btl self,vader"
         " --mca btl_vader_single_copy_mechanism none -np " +
         std::to_string(ranks) + " " + DYRET_CLI_PATH;
}

int shell(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Every evolution evaluation and individual of a run, in a fixed order: the run's bits (the
/// wall-clock times and dates left out).
std::string runBits(const std::filesystem::path& run) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(run.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::string bits;
  for (const char* sql :
       {"SELECT individual_id, attempt, status, objectives, measurements, noise_seed FROM "
        "evaluations WHERE kind = 'evolution' ORDER BY individual_id, attempt",
        "SELECT id, generation, genes, parents FROM individuals ORDER BY id"}) {
    sqlite3_stmt* statement = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &statement, nullptr), SQLITE_OK);
    while (sqlite3_step(statement) == SQLITE_ROW) {
      for (int c = 0; c < sqlite3_column_count(statement); ++c) {
        const auto* text = sqlite3_column_text(statement, c);
        bits += text ? reinterpret_cast<const char*>(text) : "NULL";
        bits += '|';
      }
      bits += '\n';
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return bits;
}

/// Evaluations stored so far (0 while the file or its tables do not exist yet).
int storedEvaluations(const std::filesystem::path& run) {
  sqlite3* db = nullptr;
  int count = 0;
  if (std::filesystem::exists(run) &&
      sqlite3_open_v2(run.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM evaluations", -1, &statement, nullptr) ==
            SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      count = sqlite3_column_int(statement, 0);
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return count;
}

std::filesystem::path experiment(const std::filesystem::path& dir, int generations) {
  const auto path = dir / ("dyret-" + std::to_string(generations) + ".yaml");
  std::ofstream(path) << "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\n"
                         "population: 6\ngenerations: "
                      << generations << "\nseed: 4\nthreads: 1\n";
  return path;
}

/// A campaign of experiment(dir, generations) at seeds 4 and 5; returns the campaign file.
std::string seedSweep(const std::filesystem::path& dir, int generations) {
  experiment(dir, generations);
  std::ofstream(dir / "sweep.yaml") << "format: dyret-campaign/1\nbase: dyret-" << generations
                                    << ".yaml\ngrid:\n  seed: [4, 5]\n";
  return (dir / "sweep.yaml").string();
}

TEST(CliMpi, TheSameRunInOneProcessAndAtTwoAndThreeRanks) {
  const auto dir = test::scratchDir("cli-mpi-ranks");
  const auto config = experiment(dir, 2).string();
  ASSERT_EQ(cli("evolve " + config + " --out " + (dir / "one.db").string()).exit_code, 0);
  const std::string one = runBits(dir / "one.db");
  ASSERT_NE(one.find('\n'), std::string::npos);
  for (int ranks : {2, 3}) {
    const auto run = dir / ("ranks-" + std::to_string(ranks) + ".db");
    ASSERT_EQ(shell(mpirun(ranks) + " evolve " + config + " --out " + run.string() + " --mpi"), 0)
        << ranks << " ranks";
    EXPECT_EQ(runBits(run), one) << ranks << " ranks";
  }
}

// A campaign over MPI: its runs one after another, each run's evaluations on the other ranks;
// every run file is the one a campaign in one process writes.
TEST(CliMpi, ACampaignOverMpiWritesTheSameRunsAsOneProcess) {
  const auto dir = test::scratchDir("cli-mpi-campaign");
  const std::string sweep = seedSweep(dir, 2);
  ASSERT_EQ(cli("campaign " + sweep + " --out " + (dir / "one").string() + " --jobs 2").exit_code,
            0);
  ASSERT_EQ(shell(mpirun(3) + " campaign " + sweep + " --out " + (dir / "mpi").string() + " --mpi"),
            0);
  for (const char* run : {"seed-4", "seed-5"}) {
    const std::string one = runBits(dir / "one/runs" / (std::string(run) + ".db"));
    ASSERT_NE(one.find('\n'), std::string::npos);
    EXPECT_EQ(runBits(dir / "mpi/runs" / (std::string(run) + ".db")), one) << run;
  }
  // --jobs with --mpi is refused (the runs go one after another over all ranks).
  EXPECT_EQ(shell("timeout 60 " + mpirun(2) + " campaign " + sweep + " --out " +
                  (dir / "jobs").string() + " --mpi --jobs 2"),
            2);
}

// Every quick campaign preset end to end under mpirun at 3 ranks: every run finished, the
// report's figures drawn (P4's hypervolume per budget among them), P3's and P5's re-evaluations
// made.
TEST(CliMpi, TheQuickCampaignPresetsRunEndToEndUnderMpi) {
  const auto dir = test::scratchDir("cli-mpi-presets");
  for (const std::string name : {"p1-quick", "p3-quick", "p5-quick", "p4-quick"}) {
    SCOPED_TRACE(name);
    const auto preset = test::resources() / "campaigns" / (name + ".yaml");
    const auto out = dir / name;
    ASSERT_EQ(
        shell(mpirun(3) + " campaign " + preset.string() + " --out " + out.string() + " --mpi"), 0);
    const auto status =
        nlohmann::json::parse(cli("campaign status " + out.string() + " --json").out);
    for (const auto& run : status["runs"]) {
      EXPECT_EQ(run["state"], "finished") << run["name"];
    }
    const CliRun report = cli("campaign report " + out.string() + " --json --plot " +
                              (dir / (name + "-plots")).string());
    ASSERT_EQ(report.exit_code, 0) << report.err;
    const auto json = nlohmann::json::parse(report.out);
    EXPECT_GE(json["groups"].size(), 2U);
    EXPECT_TRUE(std::filesystem::exists(dir / (name + "-plots") / "hypervolume.png"));
    if (name == "p4-quick") {
      ASSERT_EQ(json["budgets"].size(), 2U);  // 64 and 128 evaluations
      EXPECT_EQ(json["groups"].size(), 3U);
      EXPECT_TRUE(std::filesystem::exists(dir / (name + "-plots") / "budgets.svg"));
    }
    if (name == "p3-quick" || name == "p5-quick") {
      ASSERT_FALSE(json["reevaluations"].empty());
      EXPECT_EQ(json["reevaluations"][0]["walks_missing"], 0);
      EXPECT_FALSE(json["comparisons"].empty());
    }
  }
}

/// Starts `arguments` under mpirun at 3 ranks, the launcher in its own process group, and kills
/// the whole job with kill -9 (as a batch system's time limit would) once `run` holds
/// `evaluations` stored evaluations.
void killJobOnceStored(const std::string& arguments, const std::filesystem::path& run,
                       int evaluations) {
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    setpgid(0, 0);
    const std::string command = "exec " + mpirun(3) + " " + arguments + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && storedEvaluations(run) < evaluations) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(-launcher, SIGKILL);
  waitpid(launcher, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the ranks go with it
}

TEST(CliMpi, AJobKilledWithItsLauncherResumesToTheSameBits) {
  const auto dir = test::scratchDir("cli-mpi-kill");
  const auto config = experiment(dir, 4).string();
  ASSERT_EQ(cli("evolve " + config + " --out " + (dir / "whole.db").string()).exit_code, 0);
  const std::string whole = runBits(dir / "whole.db");
  const auto run = dir / "killed.db";
  killJobOnceStored("evolve " + config + " --out " + run.string() + " --mpi", run, 8);
  ASSERT_GE(storedEvaluations(run), 8);
  ASSERT_LT(storedEvaluations(run), 24) << "the job finished before it was killed";
  std::filesystem::copy_file(run, dir / "killed-plain.db");
  // Resumed over MPI, or in one process: the same run as never killed.
  ASSERT_EQ(shell(mpirun(2) + " resume " + run.string() + " --mpi"), 0);
  EXPECT_EQ(runBits(run), whole);
  const CliRun plain = cli("resume " + (dir / "killed-plain.db").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(runBits(dir / "killed-plain.db"), whole);
}

// A campaign over MPI killed whole in its first run: running it again over MPI ends with the
// run files of a campaign that was never stopped.
TEST(CliMpi, AKilledCampaignResumesToTheSameBits) {
  const auto dir = test::scratchDir("cli-mpi-campaign-kill");
  const std::string sweep = seedSweep(dir, 4);
  ASSERT_EQ(cli("campaign " + sweep + " --out " + (dir / "whole").string() + " --jobs 2").exit_code,
            0);
  const std::string campaign = "campaign " + sweep + " --out " + (dir / "killed").string();
  killJobOnceStored(campaign + " --mpi", dir / "killed/runs/seed-4.db", 8);
  ASSERT_GE(storedEvaluations(dir / "killed/runs/seed-4.db"), 8);
  ASSERT_LT(storedEvaluations(dir / "killed/runs/seed-4.db"), 24)
      << "the first run finished before the job was killed";
  ASSERT_EQ(shell(mpirun(3) + " " + campaign + " --mpi"), 0);
  for (const char* run : {"seed-4", "seed-5"}) {
    const std::string whole = runBits(dir / "whole/runs" / (std::string(run) + ".db"));
    ASSERT_NE(whole.find('\n'), std::string::npos);
    EXPECT_EQ(runBits(dir / "killed/runs" / (std::string(run) + ".db")), whole) << run;
  }
}

TEST(CliMpi, OneProcessAskedForMpiSaysHowToStartIt) {
  const auto dir = test::scratchDir("cli-mpi-single");
  const CliRun run =
      cli("evolve " + experiment(dir, 2).string() + " --out " + (dir / "x.db").string() + " --mpi");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("mpirun -np N"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.db"));
  // A bad config under mpirun: every rank ends, the job says 2.
  std::ofstream(dir / "bad.yaml") << "format: dyret-experiment/1\npopulation: lots\n";
  EXPECT_EQ(shell("timeout 60 " + mpirun(3) + " evolve " + (dir / "bad.yaml").string() + " --out " +
                  (dir / "bad.db").string() + " --mpi"),
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.db"));
}

}  // namespace
}  // namespace dyret
