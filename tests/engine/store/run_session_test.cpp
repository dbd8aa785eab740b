// Resuming runs: files an older version left between its separate transactions are repaired
// and end as the uninterrupted run.
#include "engine/store/run_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iterator>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"
#include "tests/support/run_file_edit.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kConfig =
    "format: dyret-experiment/1\nproblem: zdt1\ngenes: 6\npopulation: 10\ngenerations: 5\nseed: 8\n"
    "reference: [11, 11]\n";

std::string reportOf(const std::filesystem::path& path) {
  const RunReport r = buildRunReport(*RunStore::open(path, RunAccess::kRead));
  std::string text = std::to_string(r.final_hypervolume) + " " + std::to_string(r.evaluations.size());
  for (const auto& g : r.generations) {
    text += " | " + std::to_string(g.index) + ":" + std::to_string(g.hypervolume) + ":" +
            std::to_string(g.evaluations);
    for (const auto& ind : g.population) {
      text += " " + std::to_string(ind.id) + "/" + std::to_string(ind.generation) + "/" +
              std::to_string(ind.genes.size());
    }
  }
  return text;
}

// The older version wrote the generation's last evaluation, then the generation row, then the
// next generation's individuals, each in its own transaction; killed after the first, its file
// lacks the other two. (This version writes all three together.)
TEST(RunSession, RepairsWhatAnOlderVersionLeftBetweenItsTransactions) {
  const auto dir = test::scratchDir("session-repair");
  {
    auto whole = startRun(dir / "whole.db", parseExperimentConfig(kConfig, "t"), kConfig, true);
    whole->run->run();
  }
  {
    auto session = startRun(dir / "old.db", parseExperimentConfig(kConfig, "t"), kConfig, true);
    std::atomic<bool> stop{false};
    session->run->run(&stop, [&](const RunProgress& p) {
      if (p.evaluations >= 20) {
        stop = true;  // right after the evaluation that completed generation 1
      }
    });
  }
  test::editRunFile(dir / "old.db",
                    "DELETE FROM generations WHERE idx = 1; "
                    "DELETE FROM individuals WHERE generation = 2; "
                    "UPDATE manifest SET value = '1' WHERE key = 'schema_version'; "
                    "DROP TABLE writer;");
  auto resumed = resumeRun(dir / "old.db");
  resumed->run->run();
  resumed.reset();
  EXPECT_EQ(reportOf(dir / "old.db"), reportOf(dir / "whole.db"));
  const auto store = RunStore::open(dir / "old.db", RunAccess::kRead);
  const auto events = store->events();
  const auto repair = std::find_if(events.begin(), events.end(),
                                   [](const StoredEvent& e) { return e.kind == "repair"; });
  ASSERT_NE(repair, events.end());
  EXPECT_NE(repair->message.find("10 individuals"), std::string::npos) << repair->message;
  EXPECT_NE(repair->message.find("generation 1"), std::string::npos) << repair->message;
  EXPECT_EQ(store->manifest()["schema_version"], std::to_string(kRunSchemaVersion));
}

}  // namespace
}  // namespace dyret

namespace dyret {
namespace {

// A run on a robot revision file: the manifest keeps the revision's name, which is not a path;
// the run is read back (report, resume) by the file its config names.
TEST(RunSession, ARunOnARevisionFileIsReadBack) {
  const auto dir = test::scratchDir("run-session-revision-file");
  std::ifstream in(test::resources() / "robots" / "dyret-2018.yaml");
  std::string revision((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  revision.replace(revision.find("name: dyret-2018"), 16, "name: lab-dyret");
  const std::string urdf = "urdf: dyret/dyret-2018.urdf";
  revision.replace(
      revision.find(urdf), urdf.size(),
      "urdf: " + (test::resources() / "robots" / "dyret" / "dyret-2018.urdf").string());
  std::ofstream(dir / "lab-dyret.yaml") << revision;
  const std::string text = "format: dyret-experiment/1\nproblem: dyret\nrobot: " +
                           (dir / "lab-dyret.yaml").string() +
                           "\nprotocol: p4\npopulation: 2\ngenerations: 1\n";
  {
    auto session = startRun(dir / "r.db", parseExperimentConfig(text, "t"), text, true);
    session->run->run();
  }
  const auto store = RunStore::open(dir / "r.db", RunAccess::kRead);
  EXPECT_EQ(runConfig(*store).robot.name, "lab-dyret");
  EXPECT_EQ(buildRunReport(*store).evaluations.size(), 2U);

  // A comment does not change the robot; its rules do, and a run does not mix two robots.
  std::ofstream(dir / "lab-dyret.yaml") << "# the lab's robot\n" << revision;
  EXPECT_NO_THROW(resumeRun(dir / "r.db"));
  const std::string tall = "tall_fraction: 0.8";
  ASSERT_NE(revision.find(tall), std::string::npos);
  revision.replace(revision.find(tall), tall.size(), "tall_fraction: 0.7");
  std::ofstream(dir / "lab-dyret.yaml") << revision;
  try {
    resumeRun(dir / "r.db");
    ADD_FAILURE() << "resumed on another robot";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("r.db: table manifest, field robot_digest: the robot "
                                         "lab-dyret has changed since this run started"),
              std::string::npos)
        << e.what();
  }
  // Reading the run is not refused: it says what was walked.
  EXPECT_EQ(buildRunReport(*RunStore::open(dir / "r.db", RunAccess::kRead)).evaluations.size(), 2U);
}

}  // namespace
}  // namespace dyret
