#include "engine/store/run_session.h"

#include <algorithm>
#include <map>

#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/io/experiment_config.h"
#include "engine/io/run_json.h"
#include "engine/model/urdf_loader.h"

namespace dyret {

std::string programVersion() {
  return DYRET_VERSION;
}

namespace {

GenomeConstraint constraintFor(const ExperimentConfig& config) {
  if (config.isTestProblem() || config.genome.controller != DyretGenome::Controller::kHighLevel) {
    return {};
  }
  const DyretGenome genome = config.genome;
  return [genome](const std::vector<double>& genes) { return genome.withinSpeedCap(genes); };
}

std::unique_ptr<RobotModel> modelFor(const ExperimentConfig& config) {
  if (config.isTestProblem()) {
    return nullptr;
  }
  return std::make_unique<RobotModel>(loadRobotModel(bundledRobotUrdf()));
}

}  // namespace

ExperimentConfig runConfig(const RunStore& store) {
  auto manifest = store.manifest();
  ExperimentConfig config =
      parseExperimentConfig(manifest["config"], store.path().string() + " (config)");
  config.seed = std::stoull(manifest["seed"]);
  config.threads = std::stoi(manifest["threads"]);
  return config;
}

std::unique_ptr<RunSession> startRun(const std::filesystem::path& path,
                                     const ExperimentConfig& config, const std::string& config_text,
                                     bool overwrite, const BackendFactory& backend) {
  auto session = std::make_unique<RunSession>();
  session->config = config;
  session->model = modelFor(config);
  session->backend =
      backend ? backend(config, *session->model) : makeSimulationBackend(config, *session->model);
  const std::map<std::string, std::string> manifest = {
      {"seed", std::to_string(config.seed)},
      {"threads", std::to_string(config.threads)},
      {"program_version", programVersion()},
      {"git_commit", DYRET_GIT_COMMIT},
      {"backend", session->backend->name()},
      {"problem", config.problem},
      {"libraries", DYRET_LIBRARY_VERSIONS},
      {"worst_objectives", numbersToJson(config.worstObjectives())}};
  session->store = RunStore::create(path, config_text, manifest, overwrite);
  Nsga2Config nsga_config{config.resolvedPopulation(), config.variation};
  Nsga2 nsga(nsga_config, config.geneCount(), config.resolvedObjectives(), config.seed,
             constraintFor(config));
  session->store->recordIndividuals(nsga.pending());
  session->store->saveState(nsga.state());
  session->store->recordEvent("start", 0, "run created");
  session->run =
      std::make_unique<EvolutionRun>(config, std::move(nsga), *session->backend, *session->store);
  return session;
}

std::unique_ptr<RunSession> resumeRun(const std::filesystem::path& path,
                                      std::optional<int> threads,
                                      const BackendFactory& backend) {
  auto session = std::make_unique<RunSession>();
  session->store = RunStore::open(path, false);
  session->config = runConfig(*session->store);
  if (threads) {
    session->config.threads = *threads;
  }
  session->model = modelFor(session->config);
  session->backend = backend ? backend(session->config, *session->model)
                             : makeSimulationBackend(session->config, *session->model);

  // The algorithm as it was after the last recorded evaluation (or at its start).
  std::optional<Nsga2State> state = session->store->latestState();
  const ExperimentConfig& config = session->config;
  Nsga2 nsga =
      state ? Nsga2(*state, constraintFor(config))
            : Nsga2(Nsga2Config{config.resolvedPopulation(), config.variation}, config.geneCount(),
                    config.resolvedObjectives(), config.seed, constraintFor(config));
  std::vector<std::vector<double>> told;
  std::map<std::int64_t, int> attempts;
  for (const StoredEvaluation& e : session->store->evaluations()) {
    if (e.kind != "evolution") {
      continue;
    }
    attempts[e.individual_id] = std::max(attempts[e.individual_id], e.attempt);
    if (e.disposition == "told") {
      told.push_back(e.objectives);
    } else if (e.disposition == "scored_worst") {
      told.push_back(config.worstObjectives());
    }
  }
  for (const Individual& ind : nsga.pending()) {
    if (!ind.evaluated && nsga.generation() < config.generations) {
      session->resumed_in_flight.push_back(ind.id);
    }
  }
  session->store->recordEvent("resume", 0,
                              std::to_string(session->resumed_in_flight.size()) +
                                  " individuals of generation " +
                                  std::to_string(nsga.generation()) + " still to evaluate");
  session->run =
      std::make_unique<EvolutionRun>(config, std::move(nsga), *session->backend, *session->store,
                                     std::move(told), std::move(attempts));
  return session;
}

}  // namespace dyret
