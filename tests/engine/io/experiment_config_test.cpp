#include "engine/io/experiment_config.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(ExperimentConfig, DefaultsForDyret) {
  const ExperimentConfig c = parseExperimentConfig("format: dyret-experiment/1\n", "e.yaml");
  EXPECT_EQ(c.problem, "dyret");
  EXPECT_EQ(c.genome.controller, DyretGenome::Controller::kHighLevel);
  EXPECT_EQ(c.genome.morphology_genes, DyretGenome::MorphologyGenes::kUniform);
  EXPECT_EQ(c.protocol, "p3");
  EXPECT_EQ(c.surface.name, "lab-carpet");
  EXPECT_DOUBLE_EQ(c.voltage_v, 14.8);
  EXPECT_EQ(c.variation.crossover, VariationConfig::Crossover::kNone);
  EXPECT_EQ(c.variation.mutation, VariationConfig::Mutation::kGaussian);
  EXPECT_NEAR(c.variation.sigma, 1.0 / 6.0, 1e-12);
  ASSERT_EQ(c.resolvedObjectives().size(), 2U);
  EXPECT_EQ(c.resolvedObjectives()[0].name, "speed");
  EXPECT_EQ(c.resolvedReference(), (std::vector<double>{0.0, -1.0}));
  EXPECT_EQ(c.geneCount(), 10);
  EXPECT_EQ(c.physics, PhysicsEngine::kBullet);
}

TEST(ExperimentConfig, TransferabilityIsAnObjectiveOrAConstraint) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco)) GTEST_SKIP() << "no MuJoCo in this build";
  const ExperimentConfig objective = parseExperimentConfig(
      "format: dyret-experiment/1\nobjectives: [speed, engine_disagreement]\n", "e.yaml");
  EXPECT_TRUE(objective.walksInBothEngines());
  EXPECT_FALSE(objective.resolvedObjectives()[1].maximise);
  EXPECT_EQ(objective.resolvedReference()[1], 1.0);
  const ExperimentConfig constraint =
      parseExperimentConfig("format: dyret-experiment/1\nmax_engine_disagreement: 0.2\n", "e.yaml");
  EXPECT_TRUE(constraint.walksInBothEngines());
  EXPECT_FALSE(parseExperimentConfig("format: dyret-experiment/1\n", "e.yaml").walksInBothEngines());
}

TEST(ExperimentConfig, PhysicsNamesTheEngineEveryEvaluationStepsIn) {
  if (physicsEngineBuilt(PhysicsEngine::kMujoco)) {
    const ExperimentConfig c =
        parseExperimentConfig("format: dyret-experiment/1\nphysics: mujoco\n", "e.yaml");
    EXPECT_EQ(c.physics, PhysicsEngine::kMujoco);
    EXPECT_EQ(environmentOf(c).sim.physics, PhysicsEngine::kMujoco);
  } else {
    EXPECT_THROW(
        parseExperimentConfig("format: dyret-experiment/1\nphysics: mujoco\n", "e.yaml"),
        ConfigError);
  }
}

TEST(ExperimentConfig, TheServoKeysChooseHowTheServosAreSimulated) {
  const ExperimentConfig plain = parseExperimentConfig("format: dyret-experiment/1\n", "e.yaml");
  EXPECT_EQ(environmentOf(plain).sim.servo_drive, ServoDrive::kSolverMotor);
  const ExperimentConfig c =
      parseExperimentConfig("format: dyret-experiment/1\nservo_drive: torque\n", "e.yaml");
  EXPECT_EQ(c.servo_drive, ServoDrive::kJointTorque);
  EXPECT_EQ(environmentOf(c).sim.servo_drive, ServoDrive::kJointTorque);
  EXPECT_FALSE(environmentOf(c).sim.servo_rotor_inertia);
  const ExperimentConfig rotors =
      parseExperimentConfig("format: dyret-experiment/1\nservo_rotor_inertia: true\n", "e.yaml");
  EXPECT_TRUE(environmentOf(rotors).sim.servo_rotor_inertia);
}

TEST(ExperimentConfig, TheIssueExampleAndBudgets) {
  const ExperimentConfig c = parseExperimentConfig(
      "format: dyret-experiment/1\nproblem: dyret\npopulation: 8\ngenerations: 8\nseed: "
      "1\nthreads: 2\n"
      "variation: {crossover: none, mutation: gaussian, sigma: 0.1667, sigma_decay: 0.05, "
      "sigma_min: 0.05}\n",
      "e.yaml");
  EXPECT_EQ(c.threads, 2);
  EXPECT_DOUBLE_EQ(c.variation.sigma_decay, 0.05);
  const ExperimentConfig p4 = parseExperimentConfig(
      "format: dyret-experiment/1\ncontroller: variable_complexity\ncomplexity: 0.5\n"
      "population_by_complexity: true\nevaluations: 8192\nobjectives: [speed, {name: "
      "cost_of_transport}]\n",
      "p4.yaml");
  EXPECT_EQ(p4.resolvedPopulation(), 32);
  EXPECT_EQ(p4.generations, 256);
  EXPECT_FALSE(p4.resolvedObjectives()[1].maximise);
  EXPECT_EQ(p4.resolvedReference()[1], 1000.0);
  const ExperimentConfig zdt =
      parseExperimentConfig("format: dyret-experiment/1\nproblem: zdt1\nreference: [1, 1]\n", "z");
  EXPECT_EQ(zdt.variation.crossover, VariationConfig::Crossover::kSbx);
  EXPECT_EQ(zdt.geneCount(), 30);
}

TEST(ExperimentConfig, EveryPresetLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::resources() / "experiments")) {
    EXPECT_NO_THROW(loadExperimentConfig(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 9);
}

TEST(ExperimentConfig, BadConfigsNameTheLineAndKey) {
  const std::string head = "format: dyret-experiment/1\n";
  const struct {
    std::string text;
    std::string expected;
  } cases[] = {
      {"format: dyret-experiment/9\n", "e.yaml:1: format: unknown format version"},
      {head + "problem: tsp\n", "e.yaml:2: problem: 'tsp' is not one of"},
      {head + "population: 1\n", "e.yaml:2: population: 1 is outside"},
      {head + "population: eight\n", "e.yaml:2: population: expected a whole number"},
      {head + "objectives: [speed, beauty]\n",
       "e.yaml:2: objectives[1]: unknown objective 'beauty'"},
      {head + "objectives: [speed, speed]\n",
       "e.yaml:2: objectives[1]: objective 'speed' given twice"},
      {head + "surface: lava\n", "e.yaml:2: surface: 'lava' is neither a surface"},
      {head + "variation: {sigma: 3}\n", "e.yaml:2: variation.sigma: 3 is outside"},
      {head + "variation: {mutation: cosmic}\n", "e.yaml:2: variation.mutation:"},
      {head + "policy: {then: panic}\n", "e.yaml:2: policy.then:"},
      {head + "reference: [0]\n", "e.yaml:2: reference: expected 2 numbers"},
      {head + "voltage: 48\n", "e.yaml:2: voltage: 48 is outside"},
      {head + "physics: ode\n", "e.yaml:2: physics: 'ode' is not one of"},
      {head + "servo_drive: pwm\n", "e.yaml:2: servo_drive: 'pwm' is not one of"},
      {head + "max_engine_disagreement: 1.5\n",
       "e.yaml:2: max_engine_disagreement: 1.5 is outside"},
      {head + "colour: red\n", "e.yaml:2: colour: unknown key"},
      {head + "robot: dyret-2018\nsense_terrain: true\n",
       "e.yaml:3: sense_terrain: the robot dyret-2018 has no foot force sensors"},
      {"problem: zdt1\n", "e.yaml:1: format: missing"},
  };
  for (const auto& c : cases) {
    try {
      parseExperimentConfig(c.text, "e.yaml");
      ADD_FAILURE() << c.expected;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.expected, 0), 0U) << e.what();
    }
  }
}

}  // namespace
}  // namespace dyret
