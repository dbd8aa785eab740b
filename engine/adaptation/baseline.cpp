#include "engine/adaptation/baseline.h"

#include <mutex>
#include <set>
#include <tuple>

#include "engine/core/error.h"
#include "engine/core/parallel_for.h"
#include "engine/eval/evaluation.h"
#include "engine/gait/conservative_individual.h"
#include "engine/io/robot_revision_file.h"

namespace dyret {

BaselineManifest baselineManifest(const BaselinePlan& plan) {
  BaselineManifest m;
  m.robot = plan.robot.name;
  m.protocol = plan.protocol.name;
  for (const Surface& s : plan.surfaces) {
    m.surfaces.push_back(s.name);
  }
  m.seeds = plan.seeds;
  m.frequency_hz = plan.frequency_hz;
  return m;
}

BaselinePlan planOfBaseline(const BaselineManifest& manifest, const std::string& source) {
  BaselinePlan plan;
  plan.robot = resolveRobotRevision(manifest.robot, source + ": manifest: robot");
  const auto protocol = findProtocol(manifest.protocol);
  if (!protocol) {
    throw ConfigError(source + ": manifest: protocol '" + manifest.protocol + "' is not known");
  }
  plan.protocol = *protocol;
  plan.seeds = manifest.seeds;
  plan.frequency_hz = manifest.frequency_hz;
  return plan;
}

BaselineWalk walkBaselineCell(const RobotModel& model, const BaselinePlan& plan, GridCell cell,
                              const Surface& surface, int seed) {
  const double femur = cell.femurExtensionMm();
  const double tibia = cell.tibiaExtensionMm();
  const Candidate candidate =
      plan.robot.candidate(conservativeIndividualFor(femur, tibia, plan.frequency_hz),
                           Morphology::uniform(femur, tibia, plan.robot.limits));
  EvaluationEnvironment environment;
  plan.robot.applyTo(environment.sim);
  environment.surface = surface;
  environment.terrain_seed = static_cast<std::uint64_t>(seed);
  environment.sense_terrain = true;
  const EvaluationResult result = evaluateInSimulation(model, candidate, plan.protocol, environment,
                                                       static_cast<std::uint64_t>(seed));
  BaselineWalk walk;
  walk.cell = cell.index();
  walk.surface = surface.name;
  walk.seed = seed;
  walk.status = std::string(statusName(result.status));
  walk.speed_m_per_min = result.speed_m_per_min;
  if (result.status == EvaluationStatus::kOk) {
    walk.cost_of_transport = result.cost_of_transport;
  }
  walk.roughness_mse_mm2 = result.terrain_roughness_mse_mm2.value_or(0.0);
  walk.hardness = result.terrain_hardness.value_or(0.0);
  return walk;
}

void runBaseline(BaselineStore& store, const RobotModel& model, const BaselinePlan& plan,
                 int threads, const std::function<void(int, int)>& progress,
                 const std::atomic<bool>* stop) {
  std::set<std::tuple<int, std::string, int>> done;
  for (const BaselineWalk& w : store.walks()) {
    done.insert({w.cell, w.surface, w.seed});
  }
  struct Job {
    GridCell cell;
    const Surface* surface;
    int seed;
  };
  std::vector<Job> jobs;
  int total = 0;
  for (const Surface& surface : plan.surfaces) {
    for (int index = 0; index < 25; ++index) {
      for (int seed = 1; seed <= plan.seeds; ++seed) {
        ++total;
        if (!done.count({index, surface.name, seed})) {
          jobs.push_back({GridCell::ofIndex(index), &surface, seed});
        }
      }
    }
  }
  std::mutex write;
  int finished = total - static_cast<int>(jobs.size());
  if (progress) {
    progress(finished, total);
  }
  parallelFor(jobs.size(), threads, [&](std::size_t i) {
    if (stop != nullptr && stop->load()) {
      return;
    }
    const Job& job = jobs[i];
    const BaselineWalk walk = walkBaselineCell(model, plan, job.cell, *job.surface, job.seed);
    std::lock_guard lock(write);
    store.add(walk);
    ++finished;
    if (progress) {
      progress(finished, total);
    }
  });
}

CotMapModel baselineModel(const std::vector<BaselineWalk>& walks) {
  CotMapModel map;
  for (const BaselineWalk& w : walks) {
    if (w.status == "ok" && w.cost_of_transport) {
      map.add(GridCell::ofIndex(w.cell), {w.roughness_mse_mm2, w.hardness, *w.cost_of_transport});
    }
  }
  return map;
}

}  // namespace dyret
