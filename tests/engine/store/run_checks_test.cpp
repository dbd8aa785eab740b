// Run files that are valid SQLite but hold what no run writes: each is refused by name (file,
// table, field) before anything is written, by resume and by the report alike.
#include "engine/store/run_checks.h"

#include <gtest/gtest.h>

#include <atomic>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "tests/support/run_file_edit.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kConfig =
    "format: dyret-experiment/1\nproblem: zdt1\ngenes: 6\npopulation: 10\ngenerations: 5\nseed: 3\n"
    "reference: [11, 11]\n";

/// A run stopped in its third generation (25 of 50 evaluations).
std::filesystem::path stoppedRun(const std::filesystem::path& dir, const std::string& name) {
  const auto path = dir / name;
  auto session = startRun(path, parseExperimentConfig(kConfig, "t"), kConfig, true);
  std::atomic<bool> stop{false};
  session->run->run(&stop, [&](const RunProgress& p) {
    if (p.evaluations >= 25) {
      stop = true;
    }
  });
  return path;
}

struct Tampering {
  const char* name;
  std::string sql;
  std::vector<std::string> message;  ///< what the refusal must name
  bool report_refuses;               ///< rows the report reads too
};

TEST(RunChecks, TamperedRunsAreRefusedByNameAndNeverWritten) {
  const auto dir = test::scratchDir("run-checks");
  const std::string state = "(SELECT state FROM algorithm_state)";
  const Tampering cases[] = {
      {"random-state",
       "UPDATE algorithm_state SET state = json_set(state, '$.random_state', 'not an engine')",
       {"algorithm_state", "random_state"}, false},
      {"short-objectives",
       "UPDATE evaluations SET objectives = '[0.5]' WHERE id = (SELECT MIN(id) FROM evaluations)",
       {"table evaluations", "objectives", "needs 2"}, true},
      {"other-config", "UPDATE algorithm_state SET state = json_set(state, '$.gene_count', 9)",
       {"algorithm_state", "gene_count"}, false},
      {"other-population",
       "UPDATE algorithm_state SET state = json_set(state, '$.config.population', 12)",
       {"algorithm_state", "state.config"}, false},
      {"empty-pending",
       "UPDATE algorithm_state SET state = json_set(state, '$.pending', json('[]'))",
       {"algorithm_state", "pending", "needs 10"}, false},
      {"generation-beyond",
       "UPDATE algorithm_state SET state = json_set(state, '$.generation', 99)",
       {"algorithm_state", "generation", "0..5"}, false},
      {"generation-ahead",
       "UPDATE algorithm_state SET state = json_set(state, '$.generation', 4)",
       {"algorithm_state", "told evaluations"}, false},
      {"bad-genes-json",
       "UPDATE individuals SET genes = '[0.1,' WHERE id = 3", {"table individuals", "row 3",
       "genes", "not valid"}, true},
      {"genes-out-of-range",
       "UPDATE individuals SET genes = '[0.1, 2, 0.3, 0.4, 0.5, 0.6]' WHERE id = 3",
       {"table individuals", "row 3", "genes"}, true},
      {"bad-measurements",
       "UPDATE evaluations SET measurements = '{bad' WHERE id = 2",
       {"table evaluations", "row 2", "measurements"}, true},
      {"bad-seed", "UPDATE manifest SET value = 'abc' WHERE key = 'seed'",
       {"table manifest", "field seed"}, true},
      {"bad-state-json", "UPDATE algorithm_state SET state = '{\"config\": 1}'",
       {"algorithm_state", "damaged"}, false},
      {"unknown-disposition",
       "UPDATE evaluations SET disposition = 'lost' WHERE id = 4",
       {"table evaluations", "row 4", "disposition", "'lost'"}, true},
      {"missing-individual",
       "DELETE FROM individuals WHERE id = (SELECT individual_id FROM evaluations WHERE id = 5)",
       {"table evaluations", "row 5", "individual_id"}, true},
      {"generation-row-size",
       "UPDATE generations SET population = '[1, 2]' WHERE idx = 0",
       {"table generations", "row 0", "population"}, true},
      {"schema-version", "UPDATE manifest SET value = 'two' WHERE key = 'schema_version'",
       {"schema_version"}, true},
  };
  for (const Tampering& c : cases) {
    SCOPED_TRACE(c.name);
    const auto path = stoppedRun(dir, std::string(c.name) + ".db");
    test::editRunFile(path, c.sql);
    const std::string before = test::runFileDigest(path);
    const auto expectNamed = [&](const std::string& what) {
      EXPECT_EQ(what.rfind(path.string(), 0), 0U) << what;
      for (const std::string& part : c.message) {
        EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' in: " << what;
      }
    };
    try {
      resumeRun(path);
      ADD_FAILURE() << "resumed";
    } catch (const StoreError& e) {
      expectNamed(e.what());
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
    EXPECT_EQ(test::runFileDigest(path), before) << "written to";
    if (c.report_refuses) {
      try {
        buildRunReport(*RunStore::open(path, RunAccess::kRead));
        ADD_FAILURE() << "reported";
      } catch (const StoreError& e) {
        expectNamed(e.what());
      }
    }
  }
}

// A file whose pages were damaged on disk is refused by quick_check before anything is written.
TEST(RunChecks, DamagedPagesAreRefusedBeforeWriting) {
  const auto dir = test::scratchDir("run-checks-damaged");
  const auto path = stoppedRun(dir, "d.db");
  {
    // Every b-tree page header but the first page's, as a disk that lost its sectors.
    const auto pages = std::filesystem::file_size(path) / 4096;
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::string junk(12, '\x5a');
    for (std::uintmax_t page = 1; page < pages; ++page) {
      file.seekp(static_cast<std::streamoff>(page * 4096));
      file.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
  }
  const std::string before = test::runFileDigest(path);
  try {
    resumeRun(path);
    ADD_FAILURE() << "resumed a damaged file";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string(), 0), 0U) << e.what();
  }
  EXPECT_EQ(test::runFileDigest(path), before);
}

}  // namespace
}  // namespace dyret
