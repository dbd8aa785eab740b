#include "engine/evo/experiment_fields.h"

#include "engine/model/supply_voltage.h"

namespace dyret {

namespace {

using Experiment = ExperimentConfig;
using Variation = VariationConfig;

/// A field of the experiment's genome, seen from the experiment.
template <typename Field>
ConfigField<Experiment> ofGenome(const Field& inner) {
  return nestedField(inner, &Experiment::genome);
}

std::vector<std::pair<std::string, std::string>> words(std::initializer_list<const char*> list) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const char* w : list) {
    names.emplace_back(w, w);
  }
  return names;
}

}  // namespace

const ConfigFields<ExperimentConfig>& experimentFields() {
  using Genome = DyretGenome;
  static const ConfigFields<ExperimentConfig> fields = {
      choiceField("problem", "Problem", &Experiment::problem,
                  words({"dyret", "zdt1", "zdt2", "zdt3", "dtlz2"})),
      integerField("genes", "Variables", 0, 1000, &Experiment::genes),
      ofGenome(choiceField("controller", "Controller", &Genome::controller,
                           {{Genome::Controller::kHighLevel, "high_level"},
                            {Genome::Controller::kVariableComplexity, "variable_complexity"}})),
      ofGenome(numberField("complexity", "Complexity", "", 0.0, 1.0, 2, &Genome::complexity)),
      ofGenome(choiceField("morphology_genes", "Morphology genes", &Genome::morphology_genes,
                           {{Genome::MorphologyGenes::kUniform, "all"},
                            {Genome::MorphologyGenes::kFrontRear, "front_rear"},
                            {Genome::MorphologyGenes::kNone, "fixed"}})),
      choiceField("protocol", "Protocol", &Experiment::protocol,
                  words({"p1", "p3", "p4", "final"})),
      numberField("voltage", "Voltage", "V", kMinSupplyV, kMaxSupplyV, 1, &Experiment::voltage_v),
      integerField("population", "Population", 2, 10000, &Experiment::population),
      flagField("population_by_complexity", "Population by complexity",
                &Experiment::population_by_complexity),
      integerField("generations", "Generations", 1, 100000, &Experiment::generations),
      integerField("seed", "Seed", 0, 2147483647, &Experiment::seed),
      integerField("threads", "Threads", 1, 256, &Experiment::threads),
      flagField("keep_samples", "Keep raw samples", &Experiment::keep_samples),
      flagField("strict_reachability", "Out-of-reach foot targets make the gait invalid",
                &Experiment::strict_reachability),
      flagField("deterministic", "No evaluation noise", &Experiment::deterministic),
      flagField("sense_terrain", "Sense the terrain (roughness, hardness)",
                &Experiment::sense_terrain),
      choiceField("physics", "Physics engine", &Experiment::physics,
                  {{PhysicsEngine::kBullet, physicsEngineName(PhysicsEngine::kBullet)},
                   {PhysicsEngine::kMujoco, physicsEngineName(PhysicsEngine::kMujoco)}}),
      choiceField("servo_drive", "Servo drive (Bullet)", &Experiment::servo_drive,
                  {{ServoDrive::kSolverMotor, "motor"}, {ServoDrive::kJointTorque, "torque"}}),
      flagField("servo_rotor_inertia", "Servo rotor inertia", &Experiment::servo_rotor_inertia),
      numberField("max_engine_disagreement", "Most disagreement between the physics engines", "",
                  0.0, 1.0, 3, &Experiment::max_engine_disagreement),
  };
  return fields;
}

const ConfigFields<VariationConfig>& variationFields() {
  static const ConfigFields<VariationConfig> fields = {
      choiceField("crossover", "Crossover", &Variation::crossover,
                  {{Variation::Crossover::kNone, "none"}, {Variation::Crossover::kSbx, "sbx"}}),
      numberField("crossover_probability", "Crossover probability", "", 0.0, 1.0, 2,
                  &Variation::crossover_probability),
      numberField("sbx_eta", "SBX distribution index", "", 0.0, 1000.0, 1, &Variation::sbx_eta),
      choiceField("mutation", "Mutation", &Variation::mutation,
                  {{Variation::Mutation::kGaussian, "gaussian"},
                   {Variation::Mutation::kPolynomial, "polynomial"}}),
      numberField("sigma", "Mutation sigma", "", 0.0, 1.0, 3, &Variation::sigma),
      numberField("sigma_decay", "Sigma decay per generation", "", 0.0, 1.0, 3,
                  &Variation::sigma_decay),
      numberField("sigma_min", "Smallest sigma", "", 0.0, 1.0, 3, &Variation::sigma_min),
      numberField("polynomial_eta", "Polynomial distribution index", "", 0.0, 1000.0, 1,
                  &Variation::polynomial_eta),
      numberField("mutation_probability", "Mutation probability per gene (-1: 1/genes)", "",
                  -1.0, 1.0, 3, &Variation::mutation_probability),
  };
  return fields;
}

const ConfigFields<FailurePolicy>& policyFields() {
  static const ConfigFields<FailurePolicy> fields = {
      integerField("retries", "Retries", 0, 100, &FailurePolicy::retries),
      choiceField("then", "Then", &FailurePolicy::then,
                  {{FailurePolicy::Then::kScoreAsWorst, "worst"},
                   {FailurePolicy::Then::kDiscardAndRedraw, "discard"},
                   {FailurePolicy::Then::kStopAndAsk, "ask"}}),
      choiceField("falls", "Falls", &FailurePolicy::falls_are_failures,
                  {{false, "score"}, {true, "failure"}}),
  };
  return fields;
}

VariationConfig variationDefaults(bool test_problem) {
  VariationConfig v;
  if (test_problem) {
    v.crossover = VariationConfig::Crossover::kSbx;
    v.mutation = VariationConfig::Mutation::kPolynomial;
  }
  return v;
}

ExperimentConfig experimentDefaults(bool test_problem) {
  ExperimentConfig c;
  if (test_problem) {
    c.population = 100;
  }
  c.variation = variationDefaults(test_problem);
  return c;
}

}  // namespace dyret
