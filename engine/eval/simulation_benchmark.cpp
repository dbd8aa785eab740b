#include "engine/eval/simulation_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/process_memory.h"
#include "engine/eval/batch_evaluator.h"
#include "engine/eval/evaluation.h"

namespace dyret {

double median(std::vector<double> values) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::max(std::abs(reference), 1e-9);
}

}  // namespace

SimulationBenchmark runSimulationBenchmark(
    const RobotModel& model, const SimulationBenchmarkOptions& options,
    const std::function<void(const std::string&)>& progress) {
  const auto say = [&progress](const std::string& line) {
    if (progress) {
      progress(line);
    }
  };
  SimulationBenchmark bench;
  EvaluationEnvironment environment;
  environment.sim.physics = options.physics;
  bench.physics_step_s = environment.sim.time_step_s;
  const Candidate base_gait{HighLevelGait{}, Morphology{}, GroundHeightRule{}};

  // A 10 s walk: no settling, no walk back, no distance end.
  EvaluationProtocol walk10{"walk-10s", 1000.0, 10.0, false, false, 0.0, kFallTiltRad};
  std::vector<double> rtf, steps_per_s;
  for (int r = 0; r < options.repeats; ++r) {
    const EvaluationResult result = evaluateInSimulation(model, base_gait, walk10, environment, 1);
    const double simulated = result.sim_steps * environment.sim.time_step_s;
    rtf.push_back(simulated / result.wall_s);
    steps_per_s.push_back(result.sim_steps / result.wall_s);
    say("walk " + std::to_string(r + 1) + "/" + std::to_string(options.repeats) +
        ": real-time factor " + std::to_string(rtf.back()));
  }
  bench.real_time_factor_median = median(rtf);
  bench.real_time_factor_min = *std::min_element(rtf.begin(), rtf.end());
  bench.steps_per_s_median = median(steps_per_s);
  bench.steps_per_s_min = *std::min_element(steps_per_s.begin(), steps_per_s.end());

  // Thread scaling on a batch of P4 evaluations.
  const EvaluationProtocol p4 = *findProtocol("p4");
  std::vector<BatchItem> batch;
  for (int i = 0; i < options.batch_evaluations; ++i) {
    HighLevelGait gait;
    gait.step_length_mm = 150.0 + 10.0 * i;
    batch.push_back(
        {Candidate{gait, Morphology{}, GroundHeightRule{}}, static_cast<std::uint64_t>(i + 1)});
  }
  for (int threads : {1, 2}) {
    const auto start = std::chrono::steady_clock::now();
    evaluateBatch(model, batch, p4, environment, threads);
    const double rate = batch.size() / seconds(start);
    (threads == 1 ? bench.evaluations_per_s_1_thread : bench.evaluations_per_s_2_threads) = rate;
    say(std::to_string(threads) + " thread(s): " + std::to_string(rate) + " evaluations/s");
  }
  bench.thread_scaling =
      bench.evaluations_per_s_2_threads / std::max(bench.evaluations_per_s_1_thread, 1e-9);

  // Fidelity: the same evaluation at a 4x finer step.
  const EvaluationProtocol final_protocol = *findProtocol("final");
  EvaluationEnvironment fine = environment;
  fine.sim.time_step_s = environment.sim.time_step_s / 4.0;
  const EvaluationResult coarse_result =
      evaluateInSimulation(model, base_gait, final_protocol, environment, 1);
  const EvaluationResult fine_result =
      evaluateInSimulation(model, base_gait, final_protocol, fine, 1);
  bench.default_step_speed_m_per_min = coarse_result.speed_m_per_min;
  bench.fine_step_speed_m_per_min = fine_result.speed_m_per_min;
  bench.default_step_stability = coarse_result.stability;
  bench.fine_step_stability = fine_result.stability;
  bench.fidelity_speed_rel_err =
      relativeError(coarse_result.speed_m_per_min, fine_result.speed_m_per_min);
  bench.fidelity_stability_rel_err = relativeError(coarse_result.stability, fine_result.stability);
  say("fidelity: speed " + std::to_string(bench.fidelity_speed_rel_err) + ", stability " +
      std::to_string(bench.fidelity_stability_rel_err));

  // Memory: fresh worlds must not leak. Warm up, then compare the resident size.
  const EvaluationProtocol short_walk{"short", 1000.0, 1.0, false, false, 0.0, kFallTiltRad};
  const int warm_up = std::max(5, options.memory_evaluations / 5);
  std::size_t after_warm_up = 0;
  for (int i = 0; i < options.memory_evaluations + warm_up; ++i) {
    evaluateInSimulation(model, base_gait, short_walk, environment, static_cast<std::uint64_t>(i));
    if (i + 1 == warm_up) {
      after_warm_up = residentMemoryBytes();
    }
  }
  const std::size_t at_end = residentMemoryBytes();
  bench.memory_evaluations = options.memory_evaluations;
  bench.rss_growth_rel =
      after_warm_up > 0 ? (double(at_end) - double(after_warm_up)) / double(after_warm_up) : 0.0;
  say("memory: " + std::to_string(bench.rss_growth_rel) + " relative growth");
  return bench;
}

}  // namespace dyret
