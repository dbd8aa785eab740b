// A campaign's re-evaluation on the simulated robot: which individuals, resumed walk by walk,
// read back per condition.
#include "engine/campaign/campaign_reevaluation.h"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/campaign/campaign_report.h"
#include "engine/campaign/campaign_runner.h"
#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

constexpr const char* kBase =
    "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 3\ngenerations: 1\n"
    "seed: 1\n";
constexpr const char* kCampaign =
    "format: dyret-campaign/1\nbase: base.yaml\ngrid:\n  seed: [1, 2]\n"
    "reevaluate:\n  individuals: 2\n  times: 2\n  conditions:\n"
    "    - {name: 15V, voltage: 15}\n    - {name: ice, surface: ice, voltage: 12}\n";

CampaignFolder makeFolder(const std::string& name) {
  const auto dir = test::scratchDir("campaign-reevaluation-" + name);
  std::ofstream(dir / "base.yaml") << kBase;
  std::ofstream(dir / "sweep.yaml") << kCampaign;
  return prepareCampaignFolder(dir / "sweep.yaml", dir / "out");
}

TEST(CampaignReevaluation, WalksTheChosenIndividualsInEveryConditionAndResumesWalkByWalk) {
  const CampaignFolder whole = makeFolder("whole");
  const CampaignOutcome done = runCampaign(whole, {});
  ASSERT_TRUE(done.failures.empty()) << done.failures.front();
  EXPECT_TRUE(done.reevaluated);
  const auto expected = readReevaluations(whole);
  ASSERT_EQ(expected.size(), 1U);  // one group: "all"
  const GroupReevaluation& group = expected[0];
  EXPECT_EQ(group.group, "all");
  EXPECT_EQ(group.conditions, (std::vector<std::string>{"15V", "ice"}));
  EXPECT_EQ(group.walks_missing, 0);
  ASSERT_GE(group.individuals.size(), 1U);
  ASSERT_LE(group.individuals.size(), 2U);
  for (const auto& individual : group.individuals) {
    ASSERT_EQ(individual.samples.size(), 2U);
    EXPECT_EQ(individual.samples[0][0].size(), 2U);  // two walks of speed at 15 V
  }
  // The chosen ones are of the front of the final populations, best speed first.
  const auto chosen = chosenIndividuals(whole, "all", 2);
  EXPECT_EQ(chosen.front().id, group.individuals.front().id);
  if (chosen.size() == 2) {
    EXPECT_GE(chosen[0].objectives[0], chosen[1].objectives[0]);
  }

  // Stopped after three walks, then run again: the same samples, none twice.
  const CampaignFolder parts = makeFolder("parts");
  std::atomic<bool> stop{false};
  int walks = 0;
  CampaignRunOptions options;
  options.stop = &stop;
  options.on_event = [&](const CampaignEvent& e) {
    if (e.kind == CampaignEvent::Kind::kReevaluated && ++walks == 3) {
      stop = true;
    }
  };
  const CampaignOutcome stopped = runCampaign(parts, options);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.reevaluated);
  EXPECT_GT(readReevaluations(parts)[0].walks_missing, 0);
  const CampaignOutcome rest = runCampaign(parts, {});
  EXPECT_TRUE(rest.reevaluated);
  const auto resumed = readReevaluations(parts);
  ASSERT_EQ(resumed[0].individuals.size(), group.individuals.size());
  for (std::size_t i = 0; i < group.individuals.size(); ++i) {
    EXPECT_EQ(resumed[0].individuals[i].samples, group.individuals[i].samples) << i;
  }
  // The report carries it, with the conditions compared per individual and objective.
  const CampaignReport report = buildCampaignReport(parts);
  ASSERT_EQ(report.reevaluations.size(), 1U);
  EXPECT_EQ(report.reevaluations[0].comparisons.size(), group.individuals.size() * 2U);
}

TEST(CampaignReevaluation, BadSectionsAreRefusedByField) {
  const std::string head = "format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\n";
  for (const auto& [section, field] : std::vector<std::pair<std::string, std::string>>{
           {"reevaluate: {times: 2}\n", "conditions"},
           {"reevaluate: {conditions: [{name: a, voltage: 30}]}\n", "voltage"},
           {"reevaluate: {conditions: [{name: a, surface: lava}]}\n", "lava"},
           {"reevaluate: {conditions: [{name: a, protocol: p9}]}\n", "protocol"},
           {"reevaluate: {conditions: [{name: a}, {name: a}]}\n", "name"},
           {"reevaluate: {times: 0, conditions: [{name: a}]}\n", "times"},
           {"reevaluate: {individuals: 0, conditions: [{name: a}]}\n", "individuals"},
           {"reevaluate: {groups: [nobody], conditions: [{name: a}]}\n", "nobody"},
       }) {
    try {
      expandCampaign(parseCampaignSpec(head + section, "sweep.yaml"), kBase, "sweep.yaml");
      ADD_FAILURE() << "accepted: " << section;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dyret
