// The experiment's field tables drive the reader and the saved algorithm state: every described
// field is read from its key, refused outside its range or choices (by name and line), and the
// variation section goes through the NSGA-II state's JSON and back unchanged.
#include "engine/evo/experiment_fields.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/io/experiment_config.h"
#include "engine/io/robot_revision_file.h"
#include "engine/store/run_json.h"

namespace dyret {
namespace {

std::string configWith(const std::string& section, const std::string& key,
                       const std::string& value) {
  std::string text = "format: " + std::string(kExperimentFormatVersion) + "\n";
  if (section.empty()) {
    return text + key + ": " + value + "\n";
  }
  return text + section + ":\n  " + key + ": " + value + "\n";
}

template <typename Config>
std::string inRange(const ConfigField<Config>& f) {
  using Kind = typename ConfigField<Config>::Kind;
  if (f.kind == Kind::kChoice) return f.choices.back();
  if (f.kind == Kind::kFlag) return "true";
  if (f.kind == Kind::kInteger) return std::to_string(std::int64_t(f.max));
  return formatNumber(f.max);
}

template <typename Config, typename Get>
void checkTable(const ConfigFields<Config>& fields, const std::string& section, Get config_part) {
  using Kind = typename ConfigField<Config>::Kind;
  for (const ConfigField<Config>& f : fields) {
    if (f.key == "problem" || f.key == "genes") continue;  // they change what else is allowed
    SCOPED_TRACE(f.key);
    const ExperimentConfig read = parseExperimentConfig(configWith(section, f.key, inRange(f)), "t");
    const Config& part = config_part(read);
    if (f.kind == Kind::kChoice) {
      EXPECT_EQ(f.choice(part), f.choices.back());
    } else {
      EXPECT_EQ(f.number(part), f.kind == Kind::kFlag ? 1.0 : f.max);
    }
    const std::string bad = f.kind == Kind::kChoice ? "nonsense"
                            : f.kind == Kind::kFlag ? "maybe"
                            : f.kind == Kind::kInteger ? std::to_string(std::int64_t(f.max) + 1)
                                                       : formatNumber(f.max + 1.0);
    try {
      parseExperimentConfig(configWith(section, f.key, bad), "t.yaml");
      ADD_FAILURE() << f.key << ": " << bad << " was accepted";
    } catch (const ConfigError& e) {
      const std::string path = section.empty() ? f.key : section + "." + f.key;
      EXPECT_NE(std::string(e.what()).find("t.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path + ": "), std::string::npos) << e.what();
    }
  }
}

TEST(ExperimentFields, EveryFieldIsReadFromItsKeyAndRefusedOutsideItsRange) {
  checkTable(experimentFields(), "", [](const ExperimentConfig& c) -> const ExperimentConfig& {
    return c;
  });
  checkTable(variationFields(), "variation",
             [](const ExperimentConfig& c) -> const VariationConfig& { return c.variation; });
  checkTable(policyFields(), "policy",
             [](const ExperimentConfig& c) -> const FailurePolicy& { return c.policy; });
}

/// The table's defaults on the robot a config names by default (not a table field: a revision
/// file sets the robot and the genome's controller rules and ranges).
ExperimentConfig onDefaultRobot(ExperimentConfig c) {
  c.robot = resolveRobotRevision(kDefaultRobotRevision);
  c.genome.ground = c.robot.rules.ground;
  c.genome.rear_leg_offset_mm = c.robot.rules.rear_leg_offset_mm;
  c.genome.limits = c.robot.limits;
  return c;
}

TEST(ExperimentFields, TheDefaultsAreTheTablesStartingValues) {
  const ExperimentConfig robot =
      parseExperimentConfig("format: " + std::string(kExperimentFormatVersion) + "\n", "t");
  EXPECT_EQ(robot, onDefaultRobot(experimentDefaults(false)));
  const ExperimentConfig zdt = parseExperimentConfig(
      "format: " + std::string(kExperimentFormatVersion) + "\nproblem: zdt1\n", "t");
  ExperimentConfig expected = onDefaultRobot(experimentDefaults(true));
  expected.problem = "zdt1";
  EXPECT_EQ(zdt, expected);
  EXPECT_EQ(zdt.population, 100);
  EXPECT_EQ(zdt.variation.crossover, VariationConfig::Crossover::kSbx);
}

TEST(ExperimentFields, TheVariationGoesThroughTheSavedStateUnchanged) {
  Nsga2State state;
  state.config.population = 12;
  VariationConfig& v = state.config.variation;
  v.crossover = VariationConfig::Crossover::kSbx;
  v.crossover_probability = 0.7;
  v.sbx_eta = 3.25;
  v.mutation = VariationConfig::Mutation::kPolynomial;
  v.sigma = 0.1;
  v.sigma_decay = 0.01;
  v.sigma_min = 0.02;
  v.polynomial_eta = 7.5;
  v.mutation_probability = 0.3;
  state.random_state = "1 2 3";
  const Nsga2State back = nsga2StateFromJson(nsga2StateToJson(state));
  EXPECT_EQ(back.config, state.config);

  std::string damaged = nsga2StateToJson(state);
  damaged.replace(damaged.find("\"sbx\""), 5, "\"xyz\"");
  EXPECT_THROW(nsga2StateFromJson(damaged), StoreError);
}

}  // namespace
}  // namespace dyret
