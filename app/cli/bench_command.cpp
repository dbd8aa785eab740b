#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/mpi_bench.h"
#include "app/cli/physics_settings_report.h"
#include "engine/eval/engine_benchmark.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/simulation_benchmark.h"
#include "engine/eval/step_convergence.h"
#include "engine/io/gait_file.h"
#include "engine/io/experiment_config.h"
#include "engine/io/json_reports.h"
#include "engine/io/morphology_option.h"
#include "engine/io/robot_revision_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_session.h"

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

namespace dyret::cli {

namespace {

/// The evolution engine's own cost per evaluation (selection, variation, run store), measured
/// on ZDT1 whose evaluation costs next to nothing: seconds per evaluation.
double engineOverheadSPerEvaluation() {
  const std::string text =
      "format: dyret-experiment/1\nproblem: zdt1\npopulation: 64\ngenerations: 32\nseed: "
      "1\nreference: [11, 11]\n";
  const auto path =
      std::filesystem::temp_directory_path() / ("dyret-bench-" + std::to_string(getpid()) + ".db");
  const auto start = std::chrono::steady_clock::now();
  {
    auto session = startRun(path, parseExperimentConfig(text, "bench"), text, true);
    session->run->run();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code error;
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path.string() + suffix, error);
  }
  return seconds / (64.0 * 32.0);
}

/// The cells of the convergence and physics-settings tables, on the robot of P2 (dyret-2018) at
/// the paper's two voltages: P2's base gait on short and tall legs and its extended gait on tall
/// legs, and, since evolution finds gaits unlike the hand-designed ones, an evolved fast gait
/// (resources/gaits/p1-evolved-fast.yaml, short legs).
std::vector<ConvergenceCell> convergenceCells(const RobotRevision& robot) {
  const Morphology tall = robot.tallMorphology();  // 80 % of both ranges
  const auto gait = [&](const char* name) {
    return loadGaitFile(resourceDir() / "gaits" / (std::string(name) + ".yaml"), robot.limits);
  };
  const GaitFile base = gait("p2-base");
  const GaitFile extended = gait("p2-extended");
  const GaitFile fast = gait("p1-evolved-fast");
  std::vector<ConvergenceCell> cells;
  for (double voltage : {15.0, 10.0}) {
    cells.push_back({"short, base", robot.candidate(base.gait, Morphology{}, base.ground_height),
                     voltage});
    cells.push_back({"tall, base", robot.candidate(base.gait, tall, base.ground_height), voltage});
    cells.push_back({"tall, extended", robot.candidate(extended.gait, tall, extended.ground_height),
                     voltage});
    cells.push_back({"short, evolved fast",
                     robot.candidate(fast.gait, fast.morphology, fast.ground_height), voltage});
  }
  return cells;
}

/// Where those cells walk: the robot of P2 with the evaluation noise on (the seeds spread the
/// walks as the robot's), with or without the servos' rotors.
EvaluationEnvironment p2Environment(const RobotRevision& robot, bool rotor_inertia) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  robot.applyTo(noisy.sim);
  noisy.sim.servo_rotor_inertia = rotor_inertia;
  return noisy;
}

nlohmann::ordered_json convergenceJson(const StepConvergence& c) {
  nlohmann::ordered_json json;
  json["step_s"] = c.step_s;
  json["fine_step_s"] = c.fine_step_s;
  json["seeds"] = c.seeds;
  json["worst_speed_rel_err"] = c.worst_speed_rel_err;
  json["worst_speed_rel_err_upper95"] = c.worst_speed_rel_err_upper95;
  json["cells"] = nlohmann::ordered_json::array();
  for (const ConvergenceRow& r : c.rows) {
    json["cells"].push_back({{"cell", r.name},
                             {"voltage_v", r.voltage_v},
                             {"speed_m_per_min", r.speed_m_per_min},
                             {"fine_speed_m_per_min", r.fine_speed_m_per_min},
                             {"speed_rel_err", r.speed_difference.rel_err},
                             {"stability", r.stability},
                             {"fine_stability", r.fine_stability},
                             {"stability_rel_err", r.stability_difference.rel_err},
                             {"speed_difference", seededDifferenceJson(r.speed_difference)},
                             {"stability_difference", seededDifferenceJson(r.stability_difference)},
                             {"falls", r.falls},
                             {"fine_falls", r.fine_falls}});
  }
  return json;
}

}  // namespace

namespace {

/// The engine comparison as a table or JSON.
void printEngineBenchmark(const EngineBenchmark& b, bool json) {
  if (json) {
    nlohmann::ordered_json out;
    out["repeats"] = b.repeats;
    out["speedup_median"] = b.speedup_median;
    out["speedup_min"] = b.speedup_min;
    for (const EngineBenchmarkRow& r : b.rows) {
      nlohmann::ordered_json row;
      row["engine"] = physicsEngineName(r.engine);
      row["evaluation_s_median"] = r.evaluation_s_median;
      row["evaluation_s_min"] = r.evaluation_s_min;
      row["steps_per_s_median"] = r.steps_per_s_median;
      row["steps_per_s_min"] = r.steps_per_s_min;
      row["speed_m_per_min"] = r.speed_m_per_min;
      row["fine_speed_m_per_min"] = r.fine_speed_m_per_min;
      row["speed_rel_err"] = r.speed_rel_err;
      row["stability"] = r.stability;
      row["fine_stability"] = r.fine_stability;
      row["stability_rel_err"] = r.stability_rel_err;
      out["engines"].push_back(row);
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("physics engines on the P2 base gait (dyret-2018, p3, lab-carpet, 14.8 V), %d "
              "interleaved rounds\n", b.repeats);
  std::printf("  %-8s %16s %16s %12s %12s %7s %10s %10s %7s\n", "engine", "evaluation s",
              "steps/s", "speed m/min", "reference", "error", "stability", "reference", "error");
  for (const EngineBenchmarkRow& r : b.rows) {
    std::printf("  %-8s %7s (min %s) %7s (min %s) %12s %12s %6s%% %10s %10s %6s%%\n",
                physicsEngineName(r.engine).c_str(), formatFixed(r.evaluation_s_median, 3).c_str(),
                formatFixed(r.evaluation_s_min, 3).c_str(),
                formatFixed(r.steps_per_s_median, 0).c_str(),
                formatFixed(r.steps_per_s_min, 0).c_str(), formatFixed(r.speed_m_per_min, 3).c_str(),
                formatFixed(r.fine_speed_m_per_min, 3).c_str(),
                formatFixed(100 * r.speed_rel_err, 1).c_str(), formatFixed(r.stability, 4).c_str(),
                formatFixed(r.fine_stability, 4).c_str(),
                formatFixed(100 * r.stability_rel_err, 1).c_str());
  }
  std::printf("MuJoCo evaluates x%s faster (median; min x%s) (target >= 3)\n",
              formatFixed(b.speedup_median, 2).c_str(), formatFixed(b.speedup_min, 2).c_str());
}

}  // namespace

void registerBenchCommand(CLI::App& app) {
  struct Options {
    bool json = false;
    SimulationBenchmarkOptions bench;
    int convergence_seeds = 3;
    bool physics_settings = false;
    bool mpi = false;
    int mpi_evaluations = 16;
    int settings_seeds = 2;
    std::string physics = "bullet";
    bool engines = false;
    bool rotor_inertia = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Measure the simulation on this machine: real-time factor of a 10 s walk on one "
      "core, steps/s, evaluations/s at 1 and 2 threads, fidelity against a 4x finer step, "
      "memory growth over repeated evaluations");
  cmd->add_flag("--json", o->json, "print JSON (progress goes to stderr)");
  cmd->add_option("--repeats", o->bench.repeats, "runs of the 10 s walk (1..100)");
  cmd->add_option("--batch", o->bench.batch_evaluations,
                  "evaluations per thread-scaling batch (2..200)");
  cmd->add_option("--memory-evaluations", o->bench.memory_evaluations,
                  "evaluations of the memory run (10..100000)");
  cmd->add_option("--convergence-seeds", o->convergence_seeds,
                  "noise seeds per cell of the time-step convergence table (0..20; 0: skip it)");
  cmd->add_flag("--physics-settings", o->physics_settings,
                "instead: each candidate physics setting's speed and its speed and stability "
                "errors against a 1/1000 s, 50-iteration reference on the P2 cells (--repeats "
                "rounds)");
  cmd->add_option("--settings-seeds", o->settings_seeds,
                  "noise seeds per cell with --physics-settings (1..20)");
  cmd->add_option("--physics", o->physics, kPhysicsHelp);
  cmd->add_flag("--rotor-inertia", o->rotor_inertia,
                std::string(kRotorInertiaHelp) +
                    " (the convergence, physics-settings and engine tables walk with it)");
  cmd->add_flag("--engines", o->engines,
                "instead: Bullet against MuJoCo on the P2 base gait (P3 walk), timed in "
                "interleaved rounds (--repeats), each against its own 1/1000 s reference");
  cmd->add_flag("--mpi", o->mpi,
                "instead, under mpirun -np N: parallel efficiency of ranks 1..N-1 against one core, "
                "and rank 0's own cost per evaluation (--repeats rounds)");
  cmd->add_option("--mpi-evaluations", o->mpi_evaluations,
                  "P4 evaluations per round with --mpi (2..1000)");
  cmd->callback([o] {
    if (o->mpi) {
      checkRange(o->bench.repeats, 1, 100, "--repeats", "");
      checkRange(o->mpi_evaluations, 2, 1000, "--mpi-evaluations", "");
      runMpiBenchmark(o->bench.repeats, o->mpi_evaluations, o->json);
      return;
    }
    checkRange(o->bench.repeats, 1, 100, "--repeats", "");
    checkRange(o->settings_seeds, 1, 20, "--settings-seeds", "");
    o->bench.physics = requirePhysicsOption(o->physics, "--physics");
    if (o->engines) {
      SimConfig sim;
      sim.servo_rotor_inertia = o->rotor_inertia;
      const EngineBenchmark table = compareEngineSpeed(
          loadRobotModel(bundledRobotUrdf()), resolveRobotRevision("dyret-2018"), o->bench.repeats,
          [](const std::string& line) { std::cerr << "bench: engines: " << line << "\n"; }, sim);
      printEngineBenchmark(table, o->json);
      return;
    }
    if (o->physics_settings) {
      const RobotModel model = loadRobotModel(bundledRobotUrdf());
      const RobotRevision p2_robot = resolveRobotRevision("dyret-2018");
      const PhysicsSettingsComparison table = comparePhysicsSettings(
          model, convergenceCells(p2_robot), *findProtocol("p3"),
          p2Environment(p2_robot, o->rotor_inertia), candidatePhysicsSettings(),
          referencePhysicsSetting(), o->settings_seeds, o->bench.repeats,
          [](const std::string& line) { std::cerr << "bench: settings: " << line << "\n"; });
      if (o->json) {
        std::cout << physicsSettingsJson(table).dump(2) << "\n";
      } else {
        printPhysicsSettings(table);
      }
      return;
    }
    checkRange(o->convergence_seeds, 0, 20, "--convergence-seeds", "");
    checkRange(o->bench.batch_evaluations, 2, 200, "--batch", "");
    checkRange(o->bench.memory_evaluations, 10, 100000, "--memory-evaluations", "");
    const RobotModel model = loadRobotModel(bundledRobotUrdf());
    const SimulationBenchmark b = runSimulationBenchmark(
        model, o->bench, [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
    std::optional<StepConvergence> convergence;
    if (o->convergence_seeds > 0) {
      // The P2 protocol (1.5 m there and back) at the default step and a 4x finer one.
      const RobotRevision p2_robot = resolveRobotRevision("dyret-2018");
      EvaluationEnvironment noisy = p2Environment(p2_robot, o->rotor_inertia);
      noisy.sim.physics = o->bench.physics;
      convergence = measureStepConvergence(
          model, convergenceCells(p2_robot), *findProtocol("p3"), noisy, o->convergence_seeds, 4, 2,
          [](const std::string& line) { std::cerr << "bench: convergence: " << line << "\n"; });
    }
    const double overhead_s = engineOverheadSPerEvaluation();
    EvaluationEnvironment p3_environment;
    p3_environment.sim.physics = o->bench.physics;
    // Against one simulated P3 evaluation (1.5 m there and back) of the base gait, timed here.
    const EvaluationResult p3 =
        evaluateInSimulation(model, Candidate{}, *findProtocol("p3"), p3_environment, 1);
    const double p3_evaluation_s = p3.wall_s;
    const double overhead_rel = overhead_s / p3_evaluation_s;
    std::cerr << "bench: engine overhead " << overhead_s * 1000 << " ms per evaluation\n";
    if (o->json) {
      auto json = nlohmann::ordered_json::parse(simulationBenchmarkJson(b));
      json["engine_overhead_s_per_evaluation"] = overhead_s;
      json["engine_overhead_rel"] = overhead_rel;
      if (convergence) {
        json["convergence"] = convergenceJson(*convergence);
      }
      std::cout << json.dump(2) << "\n";
      return;
    }
    std::printf("physics                   %s, step %s s\n",
                physicsEngineName(o->bench.physics).c_str(), formatNumber(b.physics_step_s).c_str());
    std::printf("real-time factor, 1 core  median %s, min %s (target >= 50)\n",
                formatFixed(b.real_time_factor_median, 1).c_str(),
                formatFixed(b.real_time_factor_min, 1).c_str());
    std::printf("physics steps/s           median %s, min %s\n",
                formatFixed(b.steps_per_s_median, 0).c_str(),
                formatFixed(b.steps_per_s_min, 0).c_str());
    std::printf("evaluations/s (p4)        1 thread %s, 2 threads %s: x%s (target >= 1.8)\n",
                formatFixed(b.evaluations_per_s_1_thread, 2).c_str(),
                formatFixed(b.evaluations_per_s_2_threads, 2).c_str(),
                formatFixed(b.thread_scaling, 2).c_str());
    std::printf(
        "fidelity vs 4x finer step speed %s vs %s m/min (%s %%), stability %s vs %s (%s %%) "
        "(target <= 5 %%)\n",
        formatFixed(b.default_step_speed_m_per_min, 3).c_str(),
        formatFixed(b.fine_step_speed_m_per_min, 3).c_str(),
        formatFixed(100 * b.fidelity_speed_rel_err, 1).c_str(),
        formatFixed(b.default_step_stability, 4).c_str(),
        formatFixed(b.fine_step_stability, 4).c_str(),
        formatFixed(100 * b.fidelity_stability_rel_err, 1).c_str());
    std::printf(
        "resident memory growth    %s %% over %d evaluations after warm-up (target < 5 %%)\n",
        formatFixed(100 * b.rss_growth_rel, 2).c_str(), b.memory_evaluations);
    std::printf(
        "evolution engine          %s ms per evaluation (selection, variation, store): %s %% of a "
        "P3 evaluation (target < 1 %%)\n",
        formatFixed(1000 * overhead_s, 3).c_str(), formatFixed(100 * overhead_rel, 3).c_str());
    if (convergence) {
      std::printf(
          "\ntime-step convergence (p3, %s s against %s s, mean of %d noise seeds; target <= 5 %%;"
          "\n95 %% bound from the seeds' paired differences, * where they show the steps apart)\n",
          formatNumber(convergence->step_s).c_str(), formatNumber(convergence->fine_step_s).c_str(),
          convergence->seeds);
      std::printf("  %-20s %6s %12s %12s %8s %9s %10s %10s %8s %9s %7s\n", "cell", "volts",
                  "speed m/min", "finer", "error", "bound", "stability", "finer", "error", "bound",
                  "falls");
      for (const ConvergenceRow& r : convergence->rows) {
        std::printf("  %-20s %6s %12s %12s %7s%% %9s %10s %10s %7s%% %9s %3d/%-3d\n",
                    r.name.c_str(), formatFixed(r.voltage_v, 1).c_str(),
                    formatFixed(r.speed_m_per_min, 3).c_str(),
                    formatFixed(r.fine_speed_m_per_min, 3).c_str(),
                    formatFixed(100 * r.speed_difference.rel_err, 1).c_str(),
                    upperBoundText(r.speed_difference).c_str(), formatFixed(r.stability, 4).c_str(),
                    formatFixed(r.fine_stability, 4).c_str(),
                    formatFixed(100 * r.stability_difference.rel_err, 1).c_str(),
                    upperBoundText(r.stability_difference).c_str(), r.falls, r.fine_falls);
      }
      std::printf("  worst cell: %s %%, 95 %% bound %s %% (target <= 5 %%)\n",
                  formatFixed(100 * convergence->worst_speed_rel_err, 1).c_str(),
                  formatFixed(100 * convergence->worst_speed_rel_err_upper95, 1).c_str());
    }
  });
}

}  // namespace dyret::cli
