// What the run commands promise about run files, through the real dyret-cli: one writer per
// run, finished runs readable from read-only storage, bad values refused by name.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/cli_runner.h"
#include "tests/support/experiment_file.h"
#include "tests/support/run_file_edit.h"
#include "tests/support/run_report_json.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

using test::writeConfig;

bool waitFor(const std::function<bool()>& condition, int timeout_ms) {
  for (int waited = 0; waited < timeout_ms; waited += 20) {
    if (condition()) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

TEST(RunIntegrity, OneWriterPerRunFileAndADeadOneIsTakenOver) {
  const auto dir = test::scratchDir("cli-one-writer");
  const auto config = writeConfig(
      dir, "d.yaml", "problem: dyret\nprotocol: p4\npopulation: 4\ngenerations: 3\nseed: 7\n");
  const auto run = dir / "run.db";
  const pid_t writer = test::spawnCli({"evolve", config.string(), "--out", run.string()}, dir / "log");
  ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(run); }, 10000));
  const std::string owner = "pid " + std::to_string(writer);
  const CliRun second = cli("resume " + run.string());
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find(owner), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(run.string()), std::string::npos) << second.err;
  const CliRun overwrite =
      cli("evolve " + config.string() + " --out " + run.string() + " --overwrite");
  EXPECT_EQ(overwrite.exit_code, 2) << overwrite.err;
  EXPECT_NE(overwrite.err.find(owner), std::string::npos) << overwrite.err;
  // A note is not a second writer.
  EXPECT_EQ(cli("note " + run.string() + " --individual 1 --text 'looked fine'").exit_code, 0);

  kill(writer, SIGKILL);
  int status = 0;
  waitpid(writer, &status, 0);
  // Two resumes at once: one takes the run over, the other is refused while it writes.
  const pid_t a = test::spawnCli({"resume", run.string()}, dir / "a.out", dir / "a.err");
  const pid_t b = test::spawnCli({"resume", run.string()}, dir / "b.out", dir / "b.err");
  int status_a = 0;
  int status_b = 0;
  waitpid(a, &status_a, 0);
  waitpid(b, &status_b, 0);
  const int exit_a = WEXITSTATUS(status_a);
  const int exit_b = WEXITSTATUS(status_b);
  EXPECT_EQ(std::min(exit_a, exit_b), 0) << test::slurp(dir / "a.err") << test::slurp(dir / "b.err");
  EXPECT_EQ(std::max(exit_a, exit_b), 2) << test::slurp(dir / "a.err") << test::slurp(dir / "b.err");
  EXPECT_NE(test::slurp(dir / (exit_a == 2 ? "a.err" : "b.err")).find("being written by"),
            std::string::npos);
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "whole.db").string()).exit_code, 0);
  EXPECT_EQ(test::wholeReport(run), test::wholeReport(dir / "whole.db"));
  const CliRun report = cli("report " + run.string() + " --json");
  EXPECT_EQ(nlohmann::json::parse(report.out)["evaluations"], 12);
}

/// Runs `dyret-cli report FILE --json` as an unprivileged user when this is root (root reads
/// any file whatever its mode); returns the exit code, or -1 when it cannot.
int reportAsAnotherUser(const std::filesystem::path& run, const std::filesystem::path& out) {
  const pid_t child = fork();
  if (child == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) {
      _exit(120);
    }
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(DYRET_CLI_PATH, DYRET_CLI_PATH, "report", run.c_str(), "--json", nullptr);
    _exit(121);
  }
  int status = 0;
  waitpid(child, &status, 0);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return code == 120 || code == 121 ? -1 : code;
}

TEST(RunIntegrity, FinishedRunsAreReadFromReadOnlyStorage) {
  const auto dir = test::scratchDir("cli-read-only");
  const auto config = writeConfig(dir, "z.yaml",
                                  "problem: zdt1\npopulation: 10\ngenerations: 5\nseed: 2\n"
                                  "reference: [11, 11]\n");
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "z.db").string()).exit_code, 0);
  const auto shelf = dir / "shelf";
  std::filesystem::create_directories(shelf);
  std::filesystem::copy_file(dir / "z.db", shelf / "z.db");
  // One left in WAL mode (say a reader held it when it finished): no -wal, no -shm beside it.
  std::filesystem::copy_file(dir / "z.db", shelf / "wal.db");
  test::editRunFile(shelf / "wal.db", "PRAGMA journal_mode=WAL");
  ASSERT_FALSE(std::filesystem::exists(shelf / "wal.db-wal"));
  const auto outputs = dir / "outputs";
  std::filesystem::create_directories(outputs);
  chmod(outputs.c_str(), 0777);
  chmod((shelf / "z.db").c_str(), 0444);
  chmod((shelf / "wal.db").c_str(), 0444);
  chmod(shelf.c_str(), 0555);
  const std::string expected = test::wholeReport(dir / "z.db");
  for (const char* name : {"z.db", "wal.db"}) {
    SCOPED_TRACE(name);
    const int code = reportAsAnotherUser(shelf / name, outputs / "report.json");
    if (code == -1) {
      GTEST_SKIP() << "cannot run as an unprivileged user here";
    }
    const std::string text = test::slurp(outputs / "report.json");
    ASSERT_EQ(code, 0) << text;
    auto json = nlohmann::json::parse(text);
    json.erase("run");
    EXPECT_EQ(json.dump(), expected);
  }
  EXPECT_FALSE(std::filesystem::exists(shelf / "wal.db-shm"));
  chmod(shelf.c_str(), 0755);
}

TEST(RunIntegrity, BadValuesAndOversizedInputsExitTwoByName) {
  const auto dir = test::scratchDir("cli-run-values");
  const auto zdt = writeConfig(dir, "z.yaml", "problem: zdt1\npopulation: 4\ngenerations: 2\n");
  const auto genes = writeConfig(dir, "genes.yaml", "problem: dyret\ngenes: 5\n");
  const auto both = writeConfig(dir, "both.yaml", "problem: dyret\ngenerations: 4\nevaluations: 64\n");
  {
    std::ofstream big(dir / "big.yaml");
    big << "format: dyret-experiment/1\nproblem: zdt1\n# " << std::string(5u << 20, 'x') << "\n";
  }
  const std::string long_value(100000, '7');
  const auto echo = writeConfig(dir, "echo.yaml", "problem: zdt1\npopulation: " + long_value + "x\n");
  const std::string out = " --out " + (dir / "x.db").string();
  const struct {
    std::string args;
    const char* reason;
  } cases[] = {
      {"evolve " + zdt.string() + out + " --threads 0", "--threads"},
      {"evolve " + zdt.string() + out + " --seed -1", "--seed"},
      {"evolve " + genes.string() + out, "genes.yaml:3: genes"},
      {"evolve " + both.string() + out, "evaluations"},
      {"evolve " + (dir / "big.yaml").string() + out, "limited to 4 MiB"},
      {"evolve " + echo.string() + out, "echo.yaml:3: population"},
      {"evolve " + zdt.string() + out + " --stale-writer-after 0", "--stale-writer-after"},
      {"resume " + (dir / "x.db").string() + " --threads 0", "--threads"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args.substr(0, 200) << ": " << run.err.substr(0, 300);
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args.substr(0, 200) << ": " << run.err.substr(0, 300);
    EXPECT_LT(run.err.size(), 400U) << "a short message, not the value echoed";
    EXPECT_FALSE(std::filesystem::exists(dir / "x.db")) << c.args.substr(0, 200);
  }
}

}  // namespace
}  // namespace dyret
