#pragma once

#include <functional>
#include <string>

#include "engine/model/robot_model.h"
#include "engine/sim/physics_engine.h"

namespace dyret {

struct SimulationBenchmarkOptions {
  int repeats{5};              ///< runs of the 10 s walk (min and median are reported)
  int batch_evaluations{8};    ///< evaluations per batch for the thread-scaling figures
  int memory_evaluations{60};  ///< short evaluations for the memory-growth figure
  PhysicsEngine physics{PhysicsEngine::kBullet};
};

/// Throughput and fidelity of the simulation on this machine, measured in one run.
struct SimulationBenchmark {
  double physics_step_s{0.0};
  double real_time_factor_median{0.0};  ///< simulated / wall time of a 10 s walk, one core
  double real_time_factor_min{0.0};
  double steps_per_s_median{0.0};
  double steps_per_s_min{0.0};
  double evaluations_per_s_1_thread{0.0};  ///< p4 evaluations (1 m or 10 s)
  double evaluations_per_s_2_threads{0.0};
  double thread_scaling{0.0};          ///< 2 threads / 1 thread
  double fidelity_speed_rel_err{0.0};  ///< default step against a 4x finer step
  double fidelity_stability_rel_err{0.0};
  double fine_step_speed_m_per_min{0.0};
  double default_step_speed_m_per_min{0.0};
  double fine_step_stability{0.0};
  double default_step_stability{0.0};
  double rss_growth_rel{0.0};  ///< resident memory growth over the memory run, after warm-up
  int memory_evaluations{0};
};

/// Runs the measurements (the P2 base gait on lab-carpet at 14.8 V); `progress` gets a line per
/// stage.
SimulationBenchmark runSimulationBenchmark(
    const RobotModel& model, const SimulationBenchmarkOptions& options,
    const std::function<void(const std::string&)>& progress = {});

/// Median and minimum of a list of values.
double median(std::vector<double> values);

}  // namespace dyret
