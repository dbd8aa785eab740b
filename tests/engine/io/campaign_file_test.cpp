#include "engine/io/campaign_file.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kBase =
    "format: dyret-experiment/1\nproblem: zdt1\npopulation: 4\ngenerations: 3\nseed: 1\n";

CampaignPlan planOf(const std::string& campaign) {
  return expandCampaign(parseCampaignSpec(campaign, "sweep.yaml"), kBase, "sweep.yaml");
}

TEST(CampaignFile, ExpandsTheGridIntoOneRunPerPointTheLastAxisFastest) {
  const CampaignPlan plan = planOf(
      "format: dyret-campaign/1\nbase: base.yaml\nset: {generations: 2}\n"
      "grid:\n  genes: [4, 6]\n  seed: {from: 1, to: 3, step: 1}\nbudgets: [4, 8]\n");
  EXPECT_EQ(plan.spec.name, "sweep");
  ASSERT_EQ(plan.runs.size(), 6U);
  EXPECT_EQ(plan.runs[0].name, "genes-4_seed-1");
  EXPECT_EQ(plan.runs[1].name, "genes-4_seed-2");
  EXPECT_EQ(plan.runs[5].name, "genes-6_seed-3");
  EXPECT_EQ(plan.runs[0].group, "genes=4");
  EXPECT_EQ(plan.runs[5].group, "genes=6");
  EXPECT_EQ(plan.groups, (std::vector<std::string>{"genes=4", "genes=6"}));
  const ExperimentConfig config = parseExperimentConfig(plan.runs[4].config_text, "run");
  EXPECT_EQ(config.genes, 6);
  EXPECT_EQ(config.seed, 2U);
  EXPECT_EQ(config.generations, 2);  // from set:
  EXPECT_EQ(config.population, 4);   // from the base
  EXPECT_EQ(plan.spec.budgets, (std::vector<long long>{4, 8}));
}

TEST(CampaignFile, ARangeIsWrittenWithoutRoundingNoise) {
  const CampaignPlan plan = expandCampaign(
      parseCampaignSpec("format: dyret-campaign/1\nbase: b.yaml\n"
                        "grid: {complexity: {from: 0, to: 1, step: 0.1}}\n",
                        "p4.yaml"),
      "format: dyret-experiment/1\nproblem: dyret\ncontroller: variable_complexity\n", "p4.yaml");
  ASSERT_EQ(plan.runs.size(), 11U);
  EXPECT_EQ(plan.runs[3].name, "complexity-0.3");
  EXPECT_EQ(plan.runs[10].name, "complexity-1");
  EXPECT_DOUBLE_EQ(parseExperimentConfig(plan.runs[7].config_text, "run").genome.complexity, 0.7);
}

TEST(CampaignFile, ANamedValueSetsSeveralKeysAndAListValueMakesAReadableName) {
  const CampaignPlan plan = planOf(
      "format: dyret-campaign/1\nbase: base.yaml\ngrid:\n  setup:\n"
      "    - {name: small, population: 4, generations: 2}\n"
      "    - {name: big, population: 8, generations: 1}\n"
      "  reference: [[1.5, 2]]\n");
  ASSERT_EQ(plan.runs.size(), 2U);
  EXPECT_EQ(plan.runs[1].name, "setup-big_reference-1.5+2");
  EXPECT_EQ(plan.runs[1].group, "setup=big, reference=[1.5, 2]");
  EXPECT_EQ(plan.runs[1].evaluations_planned, 8);
  const ExperimentConfig big = parseExperimentConfig(plan.runs[1].config_text, "run");
  EXPECT_EQ(big.population, 8);
  EXPECT_EQ(big.generations, 1);
}

TEST(CampaignFile, WithoutAReplicateAxisEveryRunIsInTheGroupAll) {
  const CampaignPlan plan =
      planOf("format: dyret-campaign/1\nbase: base.yaml\ngrid: {seed: [1, 2]}\n");
  EXPECT_EQ(plan.groups, (std::vector<std::string>{"all"}));
}

TEST(CampaignFile, EveryPresetExpandsAndItsQuickVariantIsSmall) {
  for (const char* name : {"p1", "p3", "p4", "p5"}) {
    SCOPED_TRACE(name);
    const auto dir = test::resources() / "campaigns";
    const CampaignPlan full = loadCampaign(dir / (std::string(name) + ".yaml"));
    const CampaignPlan quick = loadCampaign(dir / (std::string(name) + "-quick.yaml"));
    EXPECT_GE(full.runs.size(), quick.runs.size());
    long long quick_evaluations = 0;
    for (const auto& run : quick.runs) {
      const ExperimentConfig config = parseExperimentConfig(run.config_text, run.name);
      quick_evaluations += config.generations * config.resolvedPopulation();
    }
    EXPECT_LE(quick_evaluations, 1200) << "a quick variant finishes in minutes";
  }
  const CampaignPlan p4 = loadCampaign(test::resources() / "campaigns/p4.yaml");
  EXPECT_EQ(p4.runs.size(), 11U * 25U);
  EXPECT_EQ(p4.groups.size(), 11U);
  EXPECT_EQ(p4.spec.budgets, (std::vector<long long>{64, 128, 512, 2048, 8192}));
}

struct BadCampaign {
  const char* text;
  const char* message;  ///< a part of the error
};

TEST(CampaignFile, BadFilesAreRefusedNamingTheFileAndKey) {
  const std::vector<BadCampaign> table = {
      BadCampaign{"format: dyret-campaign/2\nbase: b\ngrid: {seed: [1]}\n", "format"},
      BadCampaign{"format: dyret-campaign/1\ngrid: {seed: [1]}\n", "base"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\n", "grid"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {}\n", "grid"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: []}\n", "grid.seed"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1, 1]}\n", "twice"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: 3}\n", "grid.seed"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: {from: 1, to: 3}}\n", "step"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: {from: 3, to: 1, step: 1}}\n",
                  "to"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: {from: 0, to: 1e9, step: 1}}\n",
                  "1000"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\ncolour: red\n", "colour"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {format: [1]}\n", "format"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\nset: {seed: 2}\ngrid: {seed: [1]}\n", "set"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {colour: [1, 2]}\n", "colour"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {population: [4, -1]}\n", "population"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\nreplicate: genes\n",
                  "replicate"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\nbudgets: [8, 4]\n",
                  "budgets"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\nbudgets: [0]\n",
                  "budgets"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {genes: [4, 6]}\n"
                  "compare: [[genes=4, genes=8]]\n",
                  "genes=8"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {genes: [4, 6]}\ncompare: [genes=4]\n",
                  "pair"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {s: [{population: 4}]}\n", "name"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {s: [{name: x}]}\n", "sets no key"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {surface: [a/b, a_b]}\n",
                  "both be named"},
      BadCampaign{"format: dyret-campaign/1\nname: ../x\nbase: b\ngrid: {seed: [1]}\n", "name"},
      BadCampaign{"format: dyret-campaign/1\nbase: b\ngrid: {seed: [1]}\ngrid: {seed: [2]}\n",
                  "grid"},
      BadCampaign{"\x01\x02", "sweep.yaml"}};
  for (const BadCampaign& bad : table) {
    SCOPED_TRACE(bad.text);
    try {
      planOf(bad.text);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("sweep.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
    }
  }
}

TEST(CampaignFile, DamagedFilesAreRefusedWithAConfigErrorNeverACrash) {
  const std::string good =
      "format: dyret-campaign/1\nname: fuzz\nbase: base.yaml\nset: {generations: 2}\n"
      "grid:\n  genes: [4, 6]\n  seed: {from: 1, to: 3, step: 1}\nbudgets: [4, 8]\n"
      "compare: [[genes=4, genes=6]]\n";
  std::mt19937 random(7);
  const std::string alphabet = "{}[]:,-#\n 0123456789.ab\"'&*!|>%@";
  int refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::string text = good;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + random() % 5);
          break;
        default:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
      }
      if (text.empty()) {
        text = "x";
      }
    }
    try {
      planOf(text);
    } catch (const ConfigError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 150);
}

}  // namespace
}  // namespace dyret
