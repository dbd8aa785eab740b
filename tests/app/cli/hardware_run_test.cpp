// Supervised evolution against the emulated robot, end to end through the real executables:
// `dyret-cli robot-emulator` serving pseudo-terminals and `dyret-cli evolve --backend hardware`.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "engine/core/error.h"
#include "engine/hw/pseudo_terminal.h"
#include "engine/store/run_store.h"
#include "tests/support/cli_runner.h"
#include "tests/support/run_outcome.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;
using test::slurp;

/// `dyret-cli robot-emulator` for the length of a test.
class Emulator {
 public:
  Emulator(const std::filesystem::path& dir, const std::string& faults = "") : dir_(dir) {
    std::vector<std::string> args = {"robot-emulator", "--actuator-speed", "25", "--report",
                                     (dir / "emulator.json").string()};
    if (!faults.empty()) {
      std::ofstream(dir / "faults.yaml") << "format: dyret-emulator-faults/1\nfaults:\n" << faults;
      args.push_back("--faults");
      args.push_back((dir / "faults.yaml").string());
    }
    pid_ = test::spawnCli(args, dir / "emulator.out", dir / "emulator.err");
    for (int i = 0; i < 200 && ports_.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      const std::string line = slurp(dir / "emulator.out");
      if (line.find('}') != std::string::npos) {
        const auto json = nlohmann::json::parse(line);
        ports_ = " --backend hardware --lockstep --servo-port " +
                 json["servo_port"].get<std::string>() + " --board-port " +
                 json["board_port"].get<std::string>() + " --imu-port " +
                 json["imu_port"].get<std::string>() + " --pose " + json["pose"].get<std::string>();
      }
    }
  }
  ~Emulator() {
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  /// The hardware options of evolve and resume for this emulator.
  const std::string& ports() const { return ports_; }
  nlohmann::json stats() const { return nlohmann::json::parse(slurp(dir_ / "emulator.json")); }

 private:
  std::filesystem::path dir_;
  pid_t pid_{0};
  std::string ports_;
};

std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::vector<StoredEvent> events(const std::filesystem::path& run) {
  return RunStore::open(run, RunAccess::kRead)->events();
}

/// Every attempt ends one way: scored, fell, invalid, paused, discarded or scored as fallen.
void expectEveryAttemptAccountedFor(const std::vector<StoredEvent>& all) {
  static const std::set<std::string> endings = {"scored", "fall", "invalid", "pause", "discarded"};
  int open = 0;
  for (const StoredEvent& e : all) {
    if (e.kind == "attempt") {
      EXPECT_EQ(open, 0) << "an attempt of individual " << e.individual_id
                         << " started before the last one ended";
      open = 1;
    } else if (endings.count(e.kind)) {
      open = 0;
      EXPECT_FALSE(e.message.empty()) << e.kind << " without a reason";
    }
  }
  EXPECT_EQ(open, 0);
}

const char* kOperator = "format: dyret-operator/1\nready: auto\nafter_fall: [retry, fallen]\n";

// The scenario: the P3 preset (8 x 8) with a fall at evaluation 3, an overheating servo
// at 5 and a 3 s serial drop at 7 finishes, accounts for every attempt, sends nothing outside the
// limits and ends with the population of a fault-free run with the same seed.
TEST(HardwareRuns, ScriptedFaultsOnAP3RunAreAccountedForAndChangeNothing) {
  const auto dir = test::scratchDir("hw-p3");
  const auto op = writeFile(dir / "operator.yaml", kOperator);
  const std::string preset = (test::resources() / "experiments/p3-14v8.yaml").string();
  std::string clean_outcome;
  {
    Emulator emulator(dir);
    ASSERT_FALSE(emulator.ports().empty());
    const CliRun run = cli("evolve " + preset + " --out " + (dir / "clean.db").string() +
                           emulator.ports() + " --operator-script " + op.string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    clean_outcome = test::runOutcome(dir / "clean.db");
  }
  Emulator emulator(dir,
                    "  - {kind: fall, at_evaluation: 3}\n"
                    "  - {kind: overheat, at_evaluation: 5, servo: 4, temperature_c: 75}\n"
                    "  - {kind: link_drop, at_evaluation: 7, seconds: 3}\n");
  const CliRun run = cli("evolve " + preset + " --out " + (dir / "faulty.db").string() +
                         emulator.ports() + " --operator-script " + op.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_TRUE(summary["finished"].get<bool>());
  EXPECT_EQ(summary["evaluations"], 64);
  EXPECT_EQ(test::runOutcome(dir / "faulty.db"), clean_outcome);

  const auto stats = emulator.stats();
  EXPECT_EQ(stats["faults_fired"].size(), 3U) << stats.dump();
  EXPECT_EQ(stats["joint_goals_outside_limits"], 0);
  EXPECT_EQ(stats["joint_goals_too_fast"], 0);
  EXPECT_EQ(stats["leg_lengths_out_of_range"], 0);
  EXPECT_EQ(stats["commands_before_homing"], 0);  // the host homes the legs when it connects
  EXPECT_GT(stats["goal_writes"].get<long>(), 10000);

  const auto all = events(dir / "faulty.db");
  expectEveryAttemptAccountedFor(all);
  std::map<std::string, int> kinds;
  for (const auto& e : all)
    ++kinds[e.kind];
  EXPECT_GE(kinds["fall"], 1);
  EXPECT_GE(kinds["invalid"], 1);   // the overheated attempt
  EXPECT_GE(kinds["cooldown"], 1);  // then rest limp until 50 C
  EXPECT_GE(kinds["pause"], 1);     // the lost link
  EXPECT_GE(kinds["link_restored"], 1);
  EXPECT_GE(kinds["retry"], 3);
}

// kill -9 during a walk: resuming tells which individual was in flight, records the attempt as
// interrupted, evaluates exactly that individual first, and ends as an uninterrupted run.
TEST(HardwareRuns, AKillDuringAWalkResumesWithTheInterruptedIndividual) {
  const auto dir = test::scratchDir("hw-kill");
  const auto op = writeFile(dir / "operator.yaml", kOperator);
  const auto config = writeFile(dir / "small.yaml",
                                "format: dyret-experiment/1\nprotocol: p4\npopulation: 4\n"
                                "generations: 2\nseed: 7\n");
  Emulator emulator(dir);
  ASSERT_FALSE(emulator.ports().empty());
  const CliRun whole = cli("evolve " + config.string() + " --out " + (dir / "whole.db").string() +
                           emulator.ports() + " --operator-script " + op.string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  std::vector<std::string> args = {"evolve", config.string(), "--out",
                                   (dir / "killed.db").string()};
  std::istringstream words(emulator.ports() + " --operator-script " + op.string());
  for (std::string w; words >> w;)
    args.push_back(w);
  const pid_t pid = test::spawnCli(args, dir / "killed.out", dir / "killed.err");
  // Wait for the third walk to start, then kill mid-walk.
  for (int i = 0; i < 2000; ++i) {
    const std::string log = slurp(dir / "killed.err");
    std::size_t walks = 0;
    for (std::size_t at = log.find("[walk]"); at != std::string::npos;
         at = log.find("[walk]", at + 1)) {
      ++walks;
    }
    if (walks >= 3)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  std::int64_t in_flight = 0;
  for (const auto& e : events(dir / "killed.db")) {
    if (e.kind == "attempt")
      in_flight = e.individual_id;
  }
  const CliRun resumed = cli("resume " + (dir / "killed.db").string() + emulator.ports() +
                             " --operator-script " + op.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("individual " + std::to_string(in_flight) + " was being evaluated"),
            std::string::npos)
      << resumed.err;
  const auto all = events(dir / "killed.db");
  bool interrupted = false;
  std::int64_t first_after_resume = -1;
  for (const auto& e : all) {
    if (e.kind == "interrupted") {
      interrupted = e.individual_id == in_flight;
    } else if (interrupted && first_after_resume < 0 && e.kind == "attempt") {
      first_after_resume = e.individual_id;
    }
  }
  EXPECT_TRUE(interrupted);
  EXPECT_EQ(first_after_resume, in_flight);
  EXPECT_EQ(test::runOutcome(dir / "killed.db"), test::runOutcome(dir / "whole.db"));

  // Without a script the terminal asks; at the end of its input the operator has stopped: the
  // run stops at the first "ready?", resumable, and a scripted resume ends as the whole run.
  const CliRun asked =
      cli("evolve " + config.string() + " --out " + (dir / "asked.db").string() + emulator.ports());
  ASSERT_EQ(asked.exit_code, 0) << asked.err;
  EXPECT_NE(asked.err.find("robot on the track?"), std::string::npos) << asked.err;
  EXPECT_NE(asked.err.find("the operator stopped the run"), std::string::npos) << asked.err;
  EXPECT_FALSE(nlohmann::json::parse(asked.out)["finished"].get<bool>());
  const CliRun finished = cli("resume " + (dir / "asked.db").string() + emulator.ports() +
                              " --operator-script " + op.string());
  ASSERT_EQ(finished.exit_code, 0) << finished.err;
  EXPECT_EQ(test::runOutcome(dir / "asked.db"), test::runOutcome(dir / "whole.db"));
}

// Junk and flipped bytes on every port for 2 s in the middle of a run: the host skips, retries
// and pauses where it must; the run ends as a clean one. And devices that send only noise are
// refused with a message naming the port, before a run file exists.
TEST(HardwareRuns, GarbageOnEveryPortNeverCrashesOrCorruptsARun) {
  const auto dir = test::scratchDir("hw-noise");
  const auto op = writeFile(dir / "operator.yaml", kOperator);
  const auto config = writeFile(dir / "small.yaml",
                                "format: dyret-experiment/1\nprotocol: p4\npopulation: 4\n"
                                "generations: 2\nseed: 11\n");
  std::string clean_outcome;
  {
    Emulator emulator(dir);
    const CliRun run = cli("evolve " + config.string() + " --out " + (dir / "clean.db").string() +
                           emulator.ports() + " --operator-script " + op.string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    clean_outcome = test::runOutcome(dir / "clean.db");
  }
  {
    Emulator emulator(dir, "  - {kind: noise, at_evaluation: 2, seconds: 2}\n");
    const CliRun run = cli("evolve " + config.string() + " --out " + (dir / "noisy.db").string() +
                           emulator.ports() + " --operator-script " + op.string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(test::runOutcome(dir / "noisy.db"), clean_outcome);
    expectEveryAttemptAccountedFor(events(dir / "noisy.db"));
    const auto stats = emulator.stats();
    EXPECT_EQ(stats["faults_fired"].size(), 1U);
  }
  // Three "devices" that answer everything with random bytes.
  hw::PseudoTerminal servo("servo"), board("board"), imu("imu");
  std::atomic<bool> stop{false};
  std::thread noise([&] {
    std::mt19937_64 rng(99);
    while (!stop) {
      for (hw::PseudoTerminal* p : {&servo, &board, &imu}) {
        hw::Bytes junk(64);
        for (auto& b : junk)
          b = std::uint8_t(rng());
        try {
          hw::Bytes in;
          p->link().read(in, 0);
          p->link().write(junk);
        } catch (const Error&) {
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  const CliRun refused = cli("evolve " + config.string() + " --out " + (dir / "never.db").string() +
                             " --backend hardware --lockstep --servo-port " + servo.devicePath() +
                             " --board-port " + board.devicePath() + " --imu-port " +
                             imu.devicePath() + " --operator-script " + op.string());
  stop = true;
  noise.join();
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(servo.devicePath()), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "never.db"));
}

TEST(HardwareRuns, BadHardwareOptionsAreRefusedByName) {
  const auto dir = test::scratchDir("hw-options");
  const auto config = writeFile(dir / "c.yaml",
                                "format: dyret-experiment/1\nprotocol: p4\npopulation: 2\n"
                                "generations: 1\n");
  const auto bad_script = writeFile(dir / "op.yaml", "format: dyret-operator/1\nready: later\n");
  const struct {
    std::string args;
    const char* reason;
  } cases[] = {
      {"--backend robot", "--backend"},
      {"--backend hardware", "--servo-port"},
      {"--backend hardware --servo-port /dev/null --board-port /dev/null", "--imu-port"},
      {"--servo-port /dev/null", "need --backend hardware"},
      {"--backend hardware --servo-port /nonexistent/tty --board-port x --imu-port y",
       "/nonexistent/tty"},
      {"--backend hardware --servo-port /dev/null --board-port x --imu-port y",
       "not a serial port"},
      {"--backend hardware --servo-port a --board-port b --imu-port c --pose udp://x:1", "--pose"},
      {"--backend hardware --servo-port a --board-port b --imu-port c --overheat-c 95",
       "--overheat-c"},
      {"--backend hardware --servo-port a --board-port b --imu-port c --overheat-c 60 "
       "--cooldown-c 65",
       "--cooldown-c"},
      {"--backend hardware --servo-port a --board-port b --imu-port c --operator-script " +
           bad_script.string(),
       "ready"},
  };
  for (const auto& c : cases) {
    const CliRun run =
        cli("evolve " + config.string() + " --out " + (dir / "r.db").string() + " " + c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "r.db")) << c.args;
  }
  // A simulated run cannot be resumed on the robot.
  ASSERT_EQ(cli("evolve " + config.string() + " --out " + (dir / "sim.db").string() +
                " --seed 1 --threads 1")
                .exit_code,
            0);
  const CliRun resumed = cli("resume " + (dir / "sim.db").string() +
                             " --backend hardware --servo-port a --board-port b --imu-port c");
  EXPECT_EQ(resumed.exit_code, 2);
  EXPECT_NE(resumed.err.find("made with the simulation backend"), std::string::npos) << resumed.err;
  // Operator notes go to the run's events; an unknown individual is refused.
  EXPECT_EQ(cli("note " + (dir / "sim.db").string() + " --individual 1 --text 'slipped'").exit_code,
            0);
  bool noted = false;
  for (const auto& e : events(dir / "sim.db")) {
    noted = noted || (e.kind == "note" && e.individual_id == 1 && e.message == "slipped");
  }
  EXPECT_TRUE(noted);
  const CliRun unknown =
      cli("note " + (dir / "sim.db").string() + " --individual 999 --text 'slipped'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("999"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace dyret
