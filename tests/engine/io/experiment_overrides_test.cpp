#include "engine/io/experiment_overrides.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/text_file.h"
#include "engine/io/experiment_config.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

std::string presetText(const std::string& name) {
  const auto text = readWholeFile(test::resources() / "experiments" / (name + ".yaml"));
  EXPECT_TRUE(text.has_value());
  return text.value_or("");
}

TEST(ExperimentOverrides, ChangesOnlyTheGivenKeys) {
  const std::string base = presetText("p3-14v8");
  const std::string changed =
      overrideExperimentKeys(base, "p3-14v8.yaml",
                             {{"population", "4"},
                              {"generations", "2"},
                              {"seed", "7"},
                              {"surface", "ice"},
                              {"objectives", "[speed, cost_of_transport]"}});
  const ExperimentConfig before = parseExperimentConfig(base, "before");
  const ExperimentConfig after = parseExperimentConfig(changed, "after");
  EXPECT_EQ(after.population, 4);
  EXPECT_EQ(after.generations, 2);
  EXPECT_EQ(after.seed, 7U);
  EXPECT_EQ(after.surface.name, "ice");
  ASSERT_EQ(after.resolvedObjectives().size(), 2U);
  EXPECT_EQ(after.resolvedObjectives()[1].name, "cost_of_transport");
  // Everything else is as it was.
  EXPECT_EQ(after.genome, before.genome);
  EXPECT_EQ(after.variation, before.variation);
  EXPECT_EQ(after.protocol, before.protocol);
  EXPECT_DOUBLE_EQ(after.voltage_v, before.voltage_v);
}

TEST(ExperimentOverrides, RemovingTheBudgetLetsGenerationsDecide) {
  const std::string base = presetText("p4-complexity-05");
  const std::string changed = overrideExperimentKeys(
      base, "p4.yaml", {{"evaluations", std::nullopt}, {"generations", "3"}});
  EXPECT_EQ(parseExperimentConfig(changed, "after").generations, 3);
}

TEST(ExperimentOverrides, BadValuesNameTheField) {
  const std::string base = presetText("p3-14v8");
  const struct {
    ConfigOverride change;
    const char* expected;
  } cases[] = {
      {{"population", "-3"}, "population"},
      {{"surface", "lava"}, "surface"},
      {{"voltage", "[1, 2"}, "voltage"},
      {{"colour", "red"}, "colour"},
  };
  for (const auto& c : cases) {
    try {
      overrideExperimentKeys(base, "form", {c.change});
      ADD_FAILURE() << c.change.key << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(ExperimentOverrides, ABadOriginalIsReportedAsTheFile) {
  EXPECT_THROW(overrideExperimentKeys("format: dyret-experiment/1\npopulation: x\n", "mine.yaml",
                                      {{"seed", "2"}}),
               ConfigError);
}

}  // namespace
}  // namespace dyret
