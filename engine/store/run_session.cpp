#include "engine/store/run_session.h"

#include "engine/io/calibration_file.h"
#include "engine/io/robot_revision_file.h"

#include <algorithm>
#include <map>
#include <set>

#include "engine/core/build_info.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/io/experiment_config.h"
#include "engine/io/robot_revision_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_checks.h"
#include "engine/store/run_json.h"

namespace dyret {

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
  return std::make_unique<RobotModel>(loadRobotModel(config.robot.urdfPath()));
}

/// A kill between the separate transactions of an older version could leave out the
/// individuals of a new generation and the row of the generation just completed; the state
/// holds both, so they are written back.
void repairOlderRun(RunStore& store, const ExperimentConfig& config, const Nsga2& nsga,
                    const StoredRun& stored, const EvolutionRun& run) {
  std::set<std::int64_t> known;
  for (const StoredIndividual& ind : stored.individuals) {
    known.insert(ind.id);
  }
  std::vector<Individual> missing;
  for (const Individual& ind : nsga.population()) {
    if (known.count(ind.id) == 0) {
      missing.push_back(ind);
    }
  }
  if (nsga.generation() < config.generations) {
    for (const Individual& ind : nsga.pending()) {
      if (known.count(ind.id) == 0) {
        missing.push_back(ind);
      }
    }
  }
  std::optional<CompletedGeneration> generation;
  if (nsga.generation() > 0 && static_cast<int>(stored.generations.size()) < nsga.generation()) {
    // Nothing was told after it (the old version stopped there), so the archive is the one it
    // completed with.
    if (run.toldEvaluations() !=
        static_cast<std::int64_t>(nsga.generation()) * config.resolvedPopulation()) {
      store.fail("table generations: generation " + std::to_string(nsga.generation() - 1) +
                 " is missing and cannot be rebuilt");
    }
    generation = CompletedGeneration{nsga.generation() - 1, run.toldEvaluations(),
                                     run.archiveHypervolume(), {}};
    for (const Individual& ind : nsga.population()) {
      generation->population.push_back(ind.id);
    }
  }
  if (missing.empty() && !generation) {
    return;
  }
  std::string message = "written back after an interrupted older version:";
  if (!missing.empty()) {
    message += " " + std::to_string(missing.size()) + " individuals";
  }
  if (generation) {
    message += " generation " + std::to_string(generation->index);
  }
  store.repair(missing, generation, message);
}

// A run walks one robot from start to end: a revision file or URDF edited since the run started
// (or a newer program's bundled robot) would mix two robots in one run. Runs from before the
// digest was recorded are not checked.
void checkSameRobot(const RunStore& store, const RobotRevision& robot) {
  auto manifest = store.manifest();
  const std::string& recorded = manifest["robot_digest"];
  if (!recorded.empty() && recorded != robot.digest) {
    store.fail("table manifest, field robot_digest: the robot " + robot.name +
               " has changed since this run started (its revision file or URDF differ from the "
               "ones it was made with, program " +
               manifest["program_version"] + ", commit " + manifest["git_commit"] +
               "); resuming would walk another robot");
  }
}

}  // namespace

RunEnding runToTheEnd(RunSession& session, const std::atomic<bool>* stop,
                      const std::function<void(const RunProgress&)>& progress,
                      const std::string& stopped_by) {
  RunEnding ending;
  try {
    session.run->run(stop, progress);
  } catch (const EvaluationStopped& e) {
    ending.why = e.what();
  }
  if (ending.why.empty() && !session.run->finished()) {
    ending.why = stopped_by;
  }
  if (!ending.why.empty()) {
    session.store->recordEvent(EventKind::kPause, 0, ending.why + "; resume to continue");
  } else {
    ending.finished = true;
    session.store->recordEvent(EventKind::kFinish, 0, "all generations evaluated");
  }
  return ending;
}

ExperimentConfig runConfig(const RunStore& store) {
  auto manifest = store.manifest();
  // The robot a config without a `robot:` key ran on: the one the manifest names; a run made
  // before robot revisions ran on the built-in robot and goes on with it.
  const auto recorded = manifest.find("robot");
  const bool built_in = recorded == manifest.end() || recorded->second == RobotRevision{}.name;
  // A config that names its robot (a bundled name or a revision file) says it itself; the
  // manifest's name is then only checked against it (a revision file's name is not a path).
  RobotRevision unnamed;
  std::optional<std::string> unresolvable;
  if (!built_in) {
    try {
      unnamed = resolveRobotRevision(recorded->second, "manifest robot");
    } catch (const ConfigError& e) {
      unresolvable = e.what();
    }
  }
  ExperimentConfig config =
      parseExperimentConfig(manifest["config"], store.path().string() + " (config)", unnamed);
  if (!built_in && config.robot.name != recorded->second) {
    store.fail(unresolvable ? *unresolvable
                            : "table manifest, field robot: the run was made on " +
                                  recorded->second + ", its config names " + config.robot.name);
  }
  const auto number = [&](const char* key, std::uint64_t most) {
    const std::string& text = manifest[key];
    if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos ||
        std::stoull(text) > most) {
      store.fail(std::string("table manifest, field ") + key + ": '" + text.substr(0, 20) +
                 "' is not a number in 0.." + std::to_string(most));
    }
    return std::stoull(text);
  };
  // The calibration's values as they were when the run started (not a file that may change).
  if (const std::string& calibration = manifest["calibration"]; !calibration.empty()) {
    config.calibration =
        parseCalibration(calibration, store.path().string() + " (table manifest, calibration)");
  }
  config.seed = number("seed", 0x7fffffffffffffffULL);
  config.threads = static_cast<int>(number("threads", 256));
  return config;
}

std::unique_ptr<RunSession> startRun(const std::filesystem::path& path,
                                     const ExperimentConfig& config, const std::string& config_text,
                                     bool overwrite, const BackendFactory& backend,
                                     const WriterPolicy& policy) {
  auto session = std::make_unique<RunSession>();
  session->config = config;
  session->model = modelFor(config);
  session->backend =
      backend ? backend(config, *session->model) : makeSimulationBackend(config, *session->model);
  const std::map<std::string, std::string> manifest = {
      {"seed", std::to_string(config.seed)},
      {"threads", std::to_string(config.threads)},
      {"program_version", programVersion()},
      {"git_commit", gitCommit()},
      {"backend", session->backend->name()},
      {"problem", config.problem},
      {"robot", config.robot.name},
      {"robot_digest", config.robot.digest},
      {"libraries", libraryVersions()},
      {"worst_objectives", numbersToJson(config.worstObjectives())},
      {"calibration", config.calibration ? formatCalibration(*config.calibration) : ""}};
  Nsga2Config nsga_config{config.resolvedPopulation(), config.variation};
  Nsga2 nsga(nsga_config, config.geneCount(), config.resolvedObjectives(), config.seed,
             constraintFor(config));
  session->store = RunStore::create(path, config_text, manifest, nsga.state(), overwrite, policy);
  session->run =
      std::make_unique<EvolutionRun>(config, std::move(nsga), *session->backend, *session->store);
  return session;
}

std::unique_ptr<RunSession> resumeRun(const std::filesystem::path& path,
                                      std::optional<int> threads, const BackendFactory& backend,
                                      const WriterPolicy& policy) {
  auto session = std::make_unique<RunSession>();
  // Everything is read and checked before the first write (taking the writer's place).
  session->store = RunStore::open(path, RunAccess::kWrite);
  RunStore& store = *session->store;
  session->config = runConfig(store);
  if (threads) {
    session->config.threads = *threads;
  }
  const ExperimentConfig& config = session->config;
  checkSameRobot(store, config.robot);
  const StoredRun stored = readCheckedRun(store, config);
  // The algorithm as it was after the last recorded evaluation (or at its start).
  std::optional<Nsga2State> state = store.latestState(stored.evaluations);
  if (state) {
    checkSavedState(store, config, *state, stored);
  } else if (!stored.evaluations.empty()) {
    store.fail("table algorithm_state: no saved state, but evaluations were made");
  }
  session->model = modelFor(config);
  session->backend =
      backend ? backend(config, *session->model) : makeSimulationBackend(config, *session->model);
  store.becomeWriter(policy);

  Nsga2 nsga =
      state ? Nsga2(*state, constraintFor(config))
            : Nsga2(Nsga2Config{config.resolvedPopulation(), config.variation}, config.geneCount(),
                    config.resolvedObjectives(), config.seed, constraintFor(config));
  std::vector<std::vector<double>> told;
  std::map<std::int64_t, int> attempts;
  for (const StoredEvaluation& e : stored.evaluations) {
    if (e.kind != EvaluationKind::kEvolution) {
      continue;
    }
    attempts[e.individual_id] = std::max(attempts[e.individual_id], e.attempt);
    if (e.told()) {
      told.push_back(e.disposition == Disposition::kTold ? e.objectives : config.worstObjectives());
    }
  }
  const bool finished = nsga.generation() >= config.generations;
  for (const Individual& ind : nsga.pending()) {
    if (!ind.evaluated && !finished) {
      session->resumed_in_flight.push_back(ind.id);
    }
  }
  session->run =
      std::make_unique<EvolutionRun>(config, std::move(nsga), *session->backend, store,
                                     std::move(told), std::move(attempts));
  repairOlderRun(store, config, session->run->nsga(), stored, *session->run);
  store.recordEvent(EventKind::kResume, 0,
                    std::to_string(session->resumed_in_flight.size()) +
                        " individuals of generation " +
                        std::to_string(session->run->nsga().generation()) + " still to evaluate");
  return session;
}

}  // namespace dyret
