#include "engine/evo/experiment.h"

#include "engine/evo/test_problems.h"

namespace dyret {

EvaluationEnvironment environmentOf(const ExperimentConfig& config) {
  EvaluationEnvironment environment;
  environment.surface = config.surface;
  environment.voltage_v = config.voltage_v;
  environment.terrain_seed = config.seed;
  environment.keep_samples = config.keep_samples;
  environment.sense_terrain = config.sense_terrain;
  environment.strict_reachability = config.strict_reachability;
  environment.noise.enabled = !config.deterministic;
  config.robot.applyTo(environment.sim);
  environment.sim.physics = config.physics;
  environment.sim.servo_drive = config.servo_drive;
  environment.sim.servo_rotor_inertia = config.servo_rotor_inertia;
  if (config.calibration) {
    applyCalibration(*config.calibration, environment);
  }
  return environment;
}

std::optional<ObjectiveSpec> dyretObjective(const std::string& name) {
  if (name == "speed")
    return ObjectiveSpec{"speed", true};
  if (name == "stability")
    return ObjectiveSpec{"stability", true};
  if (name == "cost_of_transport")
    return ObjectiveSpec{"cost_of_transport", false};
  if (name == "engine_disagreement")
    return ObjectiveSpec{"engine_disagreement", false};
  return std::nullopt;
}

std::vector<ObjectiveSpec> ExperimentConfig::resolvedObjectives() const {
  if (!objectives.empty()) {
    return objectives;
  }
  if (isTestProblem()) {
    return TestProblem::named(problem, genes)->objectives();
  }
  return {*dyretObjective("speed"), *dyretObjective("stability")};
}

bool ExperimentConfig::walksInBothEngines() const {
  if (isTestProblem()) return false;
  for (const ObjectiveSpec& objective : objectives) {
    if (objective.name == "engine_disagreement") return true;
  }
  return max_engine_disagreement < 1.0;
}

std::vector<double> ExperimentConfig::resolvedReference() const {
  if (!reference.empty()) {
    return reference;
  }
  if (isTestProblem()) {
    return TestProblem::named(problem, genes)->defaultReference();
  }
  std::vector<double> ref;
  for (const auto& objective : resolvedObjectives()) {
    ref.push_back(objective.name == "stability"             ? -1.0
                  : objective.name == "speed"               ? 0.0
                  : objective.name == "engine_disagreement" ? 1.0
                                                            : 1000.0);
  }
  return ref;
}

int ExperimentConfig::resolvedPopulation() const {
  if (population_by_complexity &&
      genome.controller == DyretGenome::Controller::kVariableComplexity) {
    return populationForComplexity(genome.complexity);
  }
  return population;
}

int ExperimentConfig::geneCount() const {
  return isTestProblem() ? TestProblem::named(problem, genes)->geneCount() : genome.geneCount();
}

}  // namespace dyret
