#include "engine/store/individual_export.h"

#include <filesystem>

#include "engine/core/error.h"
#include "engine/store/run_session.h"

namespace dyret {

GaitFile exportIndividual(const RunStore& store, const std::string& run_path,
                          std::int64_t individual_id, const std::string& tool) {
  const ExperimentConfig config = runConfig(store);
  if (config.isTestProblem()) {
    throw ConfigError(run_path + ": a " + config.problem + " run has no gaits to export");
  }
  const auto individual = store.individual(individual_id);
  if (!individual) {
    throw ConfigError(run_path + ": no individual " + std::to_string(individual_id));
  }
  const Candidate candidate = config.genome.decode(individual->genes);
  GaitFile file{config.robot.name, candidate.gait, candidate.morphology, candidate.ground,
                Provenance{}};
  if (candidate.ground == GroundHeightRule{}) {
    file.ground_height.reset();
  }
  Provenance& provenance = file.provenance.emplace();
  provenance.run = run_path;
  provenance.individual = individual->id;
  provenance.generation = individual->generation;
  const auto specs = config.resolvedObjectives();
  for (const StoredEvaluation& ev : store.evaluations()) {
    if (ev.individual_id == individual->id && ev.kind == EvaluationKind::kEvolution &&
        ev.disposition == Disposition::kTold) {
      for (std::size_t k = 0; k < specs.size() && k < ev.objectives.size(); ++k) {
        provenance.objectives[specs[k].name] = ev.objectives[k];
      }
    }
  }
  provenance.date = store.manifest()["created_at"];
  provenance.tool = tool;
  return file;
}

std::string exportFileName(const std::string& run_path, std::int64_t individual_id) {
  return std::filesystem::path(run_path).stem().string() + "-individual-" +
         std::to_string(individual_id) + ".yaml";
}

}  // namespace dyret
