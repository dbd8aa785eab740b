#include "engine/store/run_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "tests/support/run_file_edit.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kZdtConfig =
    "format: dyret-experiment/1\nproblem: zdt1\ngenes: 6\npopulation: 10\ngenerations: 5\nseed: 3\n"
    "reference: [11, 11]\n";

std::string runToEnd(const std::filesystem::path& path, const std::string& text) {
  auto session = startRun(path, parseExperimentConfig(text, "test.yaml"), text, true);
  session->run->run();
  return path.string();
}

TEST(RunStore, RecordsARunThatReportsAndResumesToTheSameEnd) {
  const auto dir = test::scratchDir("store-run");
  runToEnd(dir / "a.db", kZdtConfig);
  const auto store = RunStore::open(dir / "a.db", RunAccess::kRead);
  const RunReport report = buildRunReport(*store);
  EXPECT_TRUE(report.finished);
  EXPECT_EQ(report.generations.size(), 5U);
  EXPECT_EQ(report.evaluations.size(), 50U);
  EXPECT_FALSE(report.front.empty());
  EXPECT_GT(report.final_hypervolume, 0.0);
  for (std::size_t g = 1; g < report.generations.size(); ++g) {
    EXPECT_GE(report.generations[g].hypervolume, report.generations[g - 1].hypervolume);
  }
  const auto manifest = store->manifest();
  EXPECT_EQ(manifest.at("format"), "dyret-run");
  EXPECT_EQ(manifest.at("seed"), "3");
  EXPECT_FALSE(manifest.at("git_commit").empty());
  EXPECT_EQ(store->individuals().size(), 50U);

  // Stop half way (as a kill would), resume, and end the same.
  auto session = startRun(dir / "b.db", parseExperimentConfig(kZdtConfig, "t"), kZdtConfig, true);
  std::atomic<bool> stop{false};
  int seen = 0;
  session->run->run(&stop, [&](const RunProgress&) {
    if (++seen == 23) {
      stop = true;
    }
  });
  session.reset();
  auto resumed = resumeRun(dir / "b.db");
  EXPECT_FALSE(resumed->resumed_in_flight.empty());
  resumed->run->run();
  const auto a = buildRunReport(*RunStore::open(dir / "a.db", RunAccess::kRead));
  const auto b = buildRunReport(*RunStore::open(dir / "b.db", RunAccess::kRead));
  ASSERT_EQ(a.generations.size(), b.generations.size());
  for (std::size_t i = 0; i < a.generations.back().population.size(); ++i) {
    EXPECT_EQ(a.generations.back().population[i].id, b.generations.back().population[i].id);
    EXPECT_EQ(a.generations.back().population[i].objectives,
              b.generations.back().population[i].objectives);
  }
  EXPECT_EQ(a.final_hypervolume, b.final_hypervolume);
}

TEST(RunStore, RefusesToOverwriteAndRejectsBadFiles) {
  const auto dir = test::scratchDir("store-bad");
  runToEnd(dir / "run.db", kZdtConfig);
  EXPECT_THROW(startRun(dir / "run.db", parseExperimentConfig(kZdtConfig, "t"), kZdtConfig, false),
               StoreError);

  const auto expectRefused = [](const std::filesystem::path& path, const std::string& reason) {
    const auto size_before = std::filesystem::exists(path) ? std::filesystem::file_size(path) : 0;
    try {
      RunStore::open(path, RunAccess::kAnnotate);
      ADD_FAILURE() << path << ": expected StoreError";
    } catch (const StoreError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path.string(), 0), 0U) << e.what();
    }
    if (std::filesystem::exists(path)) {
      EXPECT_EQ(std::filesystem::file_size(path), size_before) << "nothing written";
    }
  };
  expectRefused(dir / "missing.db", "no such run file");
  std::ofstream(dir / "text.db")
      << "this is not a database at all, just some text that is long enough";
  expectRefused(dir / "text.db", "not a readable run database");
  {
    // A truncated copy of a real run.
    std::ifstream in(dir / "run.db", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "truncated.db", std::ios::binary) << bytes.substr(0, 1500);
  }
  try {
    auto store = RunStore::open(dir / "truncated.db", RunAccess::kRead);
    EXPECT_THROW(buildRunReport(*store), Error);
  } catch (const StoreError&) {
    SUCCEED();  // refused at opening: fine too
  }
  // A foreign SQLite file and a newer schema.
  sqlite3* db = nullptr;
  sqlite3_open((dir / "foreign.db").c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE photos (id INTEGER)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  expectRefused(dir / "foreign.db", "not a DyRET run");
  std::filesystem::copy_file(dir / "run.db", dir / "newer.db");
  sqlite3_open((dir / "newer.db").c_str(), &db);
  sqlite3_exec(db, "UPDATE manifest SET value = '99' WHERE key = 'schema_version'", nullptr,
               nullptr, nullptr);
  sqlite3_close(db);
  expectRefused(dir / "newer.db", "newer program");
}

}  // namespace
}  // namespace dyret

namespace dyret {
namespace {

// Without raw sensor samples an 8192-evaluation run stays far under 100 MB.
TEST(RunStore, An8192EvaluationRunStaysSmall) {
  const auto dir = test::scratchDir("store-size");
  const std::string text =
      "format: dyret-experiment/1\nproblem: zdt1\npopulation: 64\ngenerations: 128\nseed: "
      "1\nreference: [11, 11]\n";
  runToEnd(dir / "big.db", text);
  std::uintmax_t bytes = 0;
  for (const char* suffix : {"", "-wal"}) {
    std::error_code error;
    const auto size = std::filesystem::file_size(dir.string() + "/big.db" + suffix, error);
    bytes += error ? 0 : size;
  }
  EXPECT_LT(bytes, 100u * 1024 * 1024);
  EXPECT_EQ(buildRunReport(*RunStore::open(dir / "big.db", RunAccess::kRead)).evaluations.size(), 8192U);
}

}  // namespace
}  // namespace dyret

namespace dyret {
namespace {

TEST(RunStore, KeepsRawSamplesWhenAsked) {
  const auto dir = test::scratchDir("store-samples");
  const std::string text =
      "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 2\ngenerations: "
      "1\nkeep_samples: true\n";
  runToEnd(dir / "s.db", text);
  const auto store = RunStore::open(dir / "s.db", RunAccess::kRead);
  const auto evaluations = store->evaluations();
  ASSERT_EQ(evaluations.size(), 2U);
  const auto samples = store->samples(evaluations[0].id);
  // 100 Hz over the walk.
  EXPECT_GT(samples.size(), 100U);
  double mean_az = 0.0;
  for (const auto& sample : samples) {
    mean_az += sample.acceleration_m_per_s2[2] / samples.size();
  }
  EXPECT_NEAR(mean_az, 9.81, 0.5);  // gravity, on average
  EXPECT_GT(samples.back().time_s, samples.front().time_s);
}

}  // namespace
}  // namespace dyret

namespace dyret {
namespace {

/// A zdt1 run stopped after `evaluations` told evaluations (its store closed, as a stopped run).
void runUntil(const std::filesystem::path& path, const std::string& text, int evaluations) {
  auto session = startRun(path, parseExperimentConfig(text, "t"), text, true);
  std::atomic<bool> stop{false};
  session->run->run(&stop, [&](const RunProgress& p) {
    if (p.evaluations >= evaluations) {
      stop = true;
    }
  });
}

std::int64_t evolutionEvaluations(const std::filesystem::path& path) {
  std::int64_t n = 0;
  for (const auto& e : RunStore::open(path, RunAccess::kRead)->evaluations()) {
    n += e.kind == EvaluationKind::kEvolution ? 1 : 0;
  }
  return n;
}

// Stop starts no further evaluation: with one thread, exactly the evaluations before the flag
// (the generation has 10).
/// The test problem's backend, saying that more outcomes have arrived for all but every
/// fourth outcome (or always), as rank 0 of a busy MPI job does.
class ArrivingTogetherBackend : public EvaluationBackend {
 public:
  ArrivingTogetherBackend(std::unique_ptr<EvaluationBackend> inner, bool always)
      : inner_(std::move(inner)), always_(always) {}
  std::string name() const override { return inner_->name(); }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override {
    inner_->evaluate(requests, done);
  }
  bool moreOutcomesWaiting() const override { return always_ || ++asked_ % 4 != 0; }

 private:
  std::unique_ptr<EvaluationBackend> inner_;
  bool always_;
  mutable int asked_{0};
};

std::size_t committedEvaluations(const std::filesystem::path& path) {
  return RunStore::open(path, RunAccess::kRead)->evaluations().size();
}

TEST(RunStore, OutcomesThatArriveTogetherShareOneCommitAndEndTheSame) {
  const auto dir = test::scratchDir("store-grouped");
  runToEnd(dir / "plain.db", kZdtConfig);
  for (const bool always : {false, true}) {
    SCOPED_TRACE(always ? "always more waiting" : "three of four");
    const auto path = dir / (always ? "always.db" : "some.db");
    const BackendFactory together = [always](const ExperimentConfig& c, const RobotModel& m) {
      return std::make_unique<ArrivingTogetherBackend>(makeSimulationBackend(c, m), always);
    };
    auto session =
        startRun(path, parseExperimentConfig(kZdtConfig, "t"), kZdtConfig, true, together);
    std::vector<std::size_t> visible;
    session->run->run(nullptr, [&](const RunProgress& p) {
      if (p.evaluations > 0) {
        visible.push_back(committedEvaluations(path));  // what a reader (or a kill) sees
      }
      if (always && p.evaluations == 5) {
        // A note written on the run's thread commits the open group first (no deadlock).
        session->store->recordEvent(EventKind::kNote, 0, "written between steps");
        EXPECT_EQ(committedEvaluations(path), 5U);
      }
    });
    ASSERT_EQ(visible.size(), 50U);
    // What should be committed after each evaluation: a step that says nothing more is waiting
    // commits its group, as does the kMaxStepsPerCommit-th step of a group, the note, and the
    // end of each generation's batch (10 evaluations).
    std::size_t committed = 0;
    int grouped = 0;
    for (std::size_t k = 1; k <= 50; ++k) {
      const bool more = always || k % 4 != 0;
      if (!more || ++grouped >= RunStore::kMaxStepsPerCommit) {
        committed = k;
        grouped = 0;
      }
      EXPECT_EQ(visible[k - 1], committed) << "after evaluation " << k;
      if (k % 10 == 0 || (always && k == 5)) {
        committed = k;
        grouped = 0;
      }
    }
    session.reset();
    EXPECT_EQ(committedEvaluations(path), 50U);
    const auto a = buildRunReport(*RunStore::open(dir / "plain.db", RunAccess::kRead));
    const auto b = buildRunReport(*RunStore::open(path, RunAccess::kRead));
    ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
    for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
      EXPECT_EQ(a.evaluations[i].objectives, b.evaluations[i].objectives);
    }
    EXPECT_EQ(a.final_hypervolume, b.final_hypervolume);
  }
}

TEST(RunStore, StopStartsNoFurtherEvaluation) {
  const auto dir = test::scratchDir("store-stop");
  runUntil(dir / "s.db", kZdtConfig, 3);
  EXPECT_EQ(evolutionEvaluations(dir / "s.db"), 3);
  auto resumed = resumeRun(dir / "s.db");
  EXPECT_EQ(resumed->resumed_in_flight.size(), 7U);
  resumed->run->run();
  resumed.reset();
  runToEnd(dir / "whole.db", kZdtConfig);
  const auto a = buildRunReport(*RunStore::open(dir / "whole.db", RunAccess::kRead));
  const auto b = buildRunReport(*RunStore::open(dir / "s.db", RunAccess::kRead));
  EXPECT_EQ(a.final_hypervolume, b.final_hypervolume);
  EXPECT_EQ(a.evaluations.size(), b.evaluations.size());
  ASSERT_EQ(a.generations.size(), b.generations.size());
  for (std::size_t g = 0; g < a.generations.size(); ++g) {
    EXPECT_EQ(a.generations[g].hypervolume, b.generations[g].hypervolume) << g;
  }
}

TEST(RunStore, OneWriterPerRun) {
  const auto dir = test::scratchDir("store-writer");
  runUntil(dir / "r.db", kZdtConfig, 4);
  {
    auto first = resumeRun(dir / "r.db");
    const auto writer = RunStore::open(dir / "r.db", RunAccess::kRead)->writer();
    ASSERT_TRUE(writer);
    EXPECT_EQ(writer->process, currentProcess());
    EXPECT_FALSE(writer->stale);
    try {
      resumeRun(dir / "r.db");
      ADD_FAILURE() << "a second writer was let in";
    } catch (const StoreError& e) {
      EXPECT_NE(std::string(e.what()).find("one writer per run"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind((dir / "r.db").string(), 0), 0U) << e.what();
    }
    // Overwriting a run being written is refused too.
    EXPECT_THROW(startRun(dir / "r.db", parseExperimentConfig(kZdtConfig, "t"), kZdtConfig, true),
                 StoreError);
  }
  // Closed: no writer left, and the next resume is let in.
  EXPECT_FALSE(RunStore::open(dir / "r.db", RunAccess::kRead)->writer());
  EXPECT_NO_THROW(resumeRun(dir / "r.db"));
}

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::vector<std::string> eventKinds(const std::filesystem::path& path) {
  std::vector<std::string> kinds;
  for (const auto& e : RunStore::open(path, RunAccess::kRead)->events()) {
    kinds.push_back(e.kind);
  }
  return kinds;
}

// A writer on another host is trusted while its heartbeat is fresh, taken over once it is
// older than the policy allows; a dead process on this host is taken over at once.
TEST(RunStore, StaleWritersAreTakenOverWithAnEvent) {
  const auto dir = test::scratchDir("store-stale");
  runUntil(dir / "r.db", kZdtConfig, 4);
  const auto claim = [&](std::int64_t pid, const std::string& host, double heartbeat) {
    test::editRunFile(dir / "r.db",
                      "INSERT OR REPLACE INTO writer VALUES (1, " + std::to_string(pid) + ", '" +
                          host + "', 'x', '2026-01-01T00:00:00Z', " + std::to_string(heartbeat) +
                          ", 'dyret')");
  };
  claim(4242, "cluster-node-7", nowSeconds());
  try {
    resumeRun(dir / "r.db", {}, {}, WriterPolicy{60.0});
    ADD_FAILURE() << "a live writer on another host was taken over";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("pid 4242 on cluster-node-7"), std::string::npos)
        << e.what();
  }
  claim(4242, "cluster-node-7", nowSeconds() - 120.0);
  EXPECT_NO_THROW(resumeRun(dir / "r.db", {}, {}, WriterPolicy{60.0}));
  auto kinds = eventKinds(dir / "r.db");
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), "takeover"), 1);

  // A process of this host that has exited (reaped or not) holds nothing.
  const pid_t child = fork();
  if (child == 0) {
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  claim(child, currentProcess().host, nowSeconds());
  EXPECT_NO_THROW(resumeRun(dir / "r.db"));
  kinds = eventKinds(dir / "r.db");
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), "takeover"), 2);
}

// A run that nobody writes is a single file in rollback-journal mode (no -wal, no -shm needed).
TEST(RunStore, AClosedRunIsOnePlainFile) {
  const auto dir = test::scratchDir("store-plain");
  runToEnd(dir / "f.db", kZdtConfig);
  EXPECT_FALSE(std::filesystem::exists(dir / "f.db-wal"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f.db-shm"));
  std::ifstream in(dir / "f.db", std::ios::binary);
  std::string header(20, '\0');
  in.read(header.data(), 20);
  EXPECT_EQ(header[18], 1) << "file format write version: 1 = rollback journal, 2 = WAL";
  // No temporary file is left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(RunStore, ReadersAndAnnotatorsDoNotWriteTheEvolution) {
  const auto dir = test::scratchDir("store-access");
  runUntil(dir / "r.db", kZdtConfig, 2);
  const auto reader = RunStore::open(dir / "r.db", RunAccess::kRead);
  try {
    reader->recordEvent(EventKind::kNote, 1, "x");
    ADD_FAILURE() << "a reader wrote";
  } catch (const StoreError& e) {
    // SQLite's own words ("attempt to write a readonly database"), after the run file's name.
    EXPECT_EQ(std::string(e.what()).rfind((dir / "r.db").string() + ": ", 0), 0U) << e.what();
  }
  const auto annotator = RunStore::open(dir / "r.db", RunAccess::kAnnotate);
  EXPECT_NO_THROW(annotator->recordEvent(EventKind::kNote, 1, "slipped"));
  // Opened for writing but not (yet) the writer: nothing of the evolution is written.
  const auto writer = RunStore::open(dir / "r.db", RunAccess::kWrite);
  EXPECT_THROW(writer->recordEvent(EventKind::kPause, 0, "x"), StoreError);
}

}  // namespace
}  // namespace dyret
