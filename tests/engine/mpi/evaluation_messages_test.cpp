// The messages between rank 0 and the evaluating ranks: every field comes back as it went, and a
// truncated or damaged message is an Error naming the field, never a read past its bytes.
#include "engine/mpi/evaluation_messages.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"

namespace dyret::mpi {
namespace {

WorkResult aResult() {
  WorkResult r;
  r.index = 7;
  r.outcome.status = EvaluationStatus::kFell;
  r.outcome.reason = "tilted past 45 degrees";
  r.outcome.objectives = {0.0, -1.0, 1e300};
  r.outcome.measurements = {{"distance_m", 0.25}, {"sim_steps", 1234.0}};
  SensorSample s{};
  s.time_s = 0.5F;
  s.position_m[2] = 0.4F;
  r.outcome.samples = {s, s};
  r.outcome.wall_s = 0.125;
  return r;
}

TEST(EvaluationMessages, EveryFieldComesBack) {
  WorkerSetup setup{"format: dyret-experiment/1\n", "x.yaml", "dyret-2018", "", 42};
  const WorkerSetup s = unpackSetup(pack(setup));
  EXPECT_EQ(s.config_text, setup.config_text);
  EXPECT_EQ(s.source, "x.yaml");
  EXPECT_EQ(s.robot, "dyret-2018");
  EXPECT_EQ(s.seed, 42U);

  WorkItem item{3, EvaluationRequest{17, 2, {0.1, 0.5, 0.9}, 99}};
  const WorkItem i = unpackItem(pack(item));
  EXPECT_EQ(i.index, 3U);
  EXPECT_EQ(i.request.individual_id, 17);
  EXPECT_EQ(i.request.attempt, 2);
  EXPECT_EQ(i.request.genes, item.request.genes);
  EXPECT_EQ(i.request.noise_seed, 99U);

  const WorkResult r = unpackResult(pack(aResult()));
  EXPECT_EQ(r.index, 7U);
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.outcome.status, EvaluationStatus::kFell);
  EXPECT_EQ(r.outcome.reason, "tilted past 45 degrees");
  EXPECT_EQ(r.outcome.objectives, aResult().outcome.objectives);
  EXPECT_EQ(r.outcome.measurements, aResult().outcome.measurements);
  ASSERT_EQ(r.outcome.samples.size(), 2U);
  EXPECT_EQ(r.outcome.samples[1].position_m[2], 0.4F);
  EXPECT_EQ(r.outcome.wall_s, 0.125);

  const WorkerReady ready = unpackReady(pack(WorkerReady{0.02, 0.31, 0.006, "no such robot"}));
  EXPECT_EQ(ready.loaded_s, 0.02);
  EXPECT_EQ(ready.started_s, 0.31);
  EXPECT_EQ(ready.setup_s, 0.006);
  EXPECT_EQ(ready.error, "no such robot");

  WorkResult failed;
  failed.index = 1;
  failed.failed = true;
  failed.error = "model: no such file";
  const WorkResult f = unpackResult(pack(failed));
  EXPECT_TRUE(f.failed);
  EXPECT_EQ(f.error, "model: no such file");
}

TEST(EvaluationMessages, EveryTruncationIsAnErrorNamingTheField) {
  const std::vector<std::uint8_t> whole = pack(aResult());
  for (std::size_t n = 0; n < whole.size(); ++n) {
    const std::vector<std::uint8_t> cut(whole.begin(), whole.begin() + long(n));
    try {
      unpackResult(cut);
      ADD_FAILURE() << "a message cut at " << n << " bytes was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("evaluation result message of " + std::to_string(n)),
                std::string::npos)
          << e.what();
    }
  }
  std::vector<std::uint8_t> longer = whole;
  longer.push_back(0);
  EXPECT_THROW(unpackResult(longer), Error);
}

TEST(EvaluationMessages, RandomDamageNeverCrashes) {
  const std::vector<std::vector<std::uint8_t>> messages = {
      pack(aResult()), pack(WorkItem{3, EvaluationRequest{17, 2, {0.1, 0.5}, 99}}),
      pack(WorkerSetup{"text", "s", "r", "c", 1}), pack(WorkerReady{0.1, 0.2, 0.3, "e"})};
  std::mt19937_64 random(5);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> bytes = messages[std::size_t(trial) % messages.size()];
    const int flips = 1 + int(random() % 4);
    for (int k = 0; k < flips; ++k) {
      bytes[random() % bytes.size()] = static_cast<std::uint8_t>(random());
    }
    // Either it reads (a damaged number is still a number) or it says why: no crash, no hang.
    try {
      switch (trial % 4) {
        case 0:
          unpackResult(bytes);
          break;
        case 1:
          unpackItem(bytes);
          break;
        case 2:
          unpackSetup(bytes);
          break;
        default:
          unpackReady(bytes);
          break;
      }
    } catch (const Error&) {
    }
  }
  // A huge length is refused before anything is allocated.
  std::vector<std::uint8_t> huge = pack(WorkItem{});
  for (std::size_t k = huge.size() - 8; k < huge.size(); ++k) {
    huge[k] = 0xff;  // the genes' count
  }
  EXPECT_THROW(unpackItem(huge), Error);
}

}  // namespace
}  // namespace dyret::mpi
