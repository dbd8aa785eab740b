#include "engine/eval/engine_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/eval/cross_engine.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/physics_factory.h"
#include "engine/eval/protocol.h"
#include "engine/eval/simulation_benchmark.h"

namespace dyret {

EngineBenchmark compareEngineSpeed(const RobotModel& model, const RobotRevision& robot, int repeats,
                                   const std::function<void(const std::string&)>& progress,
                                   const SimConfig& sim) {
  requirePhysicsEngine(PhysicsEngine::kMujoco, "--engines");
  const Candidate base_gait = robot.candidate(HighLevelGait{}, Morphology{});
  const EvaluationProtocol& p3 = *findProtocol("p3");
  const PhysicsEngine engines[2] = {PhysicsEngine::kBullet, PhysicsEngine::kMujoco};

  // Both engines walk the same settings with the revision's on top.
  const auto environmentFor = [&](PhysicsEngine engine) {
    EvaluationEnvironment environment;
    environment.sim = sim;
    robot.applyTo(environment.sim);
    environment.sim.physics = engine;
    return environment;
  };
  EngineBenchmark bench;
  bench.repeats = repeats;
  std::vector<double> wall[2], steps[2], speedups;
  EvaluationResult last[2];
  for (int r = 0; r < repeats; ++r) {
    double round[2] = {0.0, 0.0};
    for (int e = 0; e < 2; ++e) {
      const EvaluationEnvironment environment = environmentFor(engines[e]);
      const auto start = std::chrono::steady_clock::now();
      last[e] = evaluateInSimulation(model, base_gait, p3, environment, 1);
      round[e] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      wall[e].push_back(round[e]);
      steps[e].push_back(double(last[e].sim_steps) / round[e]);
    }
    speedups.push_back(round[0] / round[1]);
    if (progress) {
      progress("round " + std::to_string(r + 1) + "/" + std::to_string(repeats) + ": bullet " +
               std::to_string(round[0]) + " s, mujoco " + std::to_string(round[1]) + " s");
    }
  }
  bench.speedup_median = median(speedups);
  bench.speedup_min = *std::min_element(speedups.begin(), speedups.end());
  for (int e = 0; e < 2; ++e) {
    EngineBenchmarkRow row;
    row.engine = engines[e];
    row.evaluation_s_median = median(wall[e]);
    row.evaluation_s_min = *std::min_element(wall[e].begin(), wall[e].end());
    row.steps_per_s_median = median(steps[e]);
    row.steps_per_s_min = *std::min_element(steps[e].begin(), steps[e].end());
    row.speed_m_per_min = last[e].speed_m_per_min;
    row.stability = last[e].stability;
    // Each engine against its own fine reference.
    EvaluationEnvironment fine = environmentFor(engines[e]);
    fine.sim.time_step_s = 1.0 / 1000.0;
    fine.sim.solver_iterations = 50;
    const EvaluationResult reference = evaluateInSimulation(model, base_gait, p3, fine, 1);
    row.fine_speed_m_per_min = reference.speed_m_per_min;
    row.fine_stability = reference.stability;
    row.speed_rel_err = relativeDifference(row.speed_m_per_min, row.fine_speed_m_per_min, 1e-9);
    row.stability_rel_err = relativeDifference(row.stability, row.fine_stability, 1e-9);
    if (progress)
      progress(physicsEngineName(engines[e]) + ": fine reference walked");
    bench.rows.push_back(row);
  }
  return bench;
}

}  // namespace dyret
