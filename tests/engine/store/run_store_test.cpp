#include "engine/store/run_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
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
