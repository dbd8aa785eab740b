#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/eval/fidelity.h"
#include "engine/io/calibration_file.h"
#include "engine/io/measurements_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/sim/physics_engine.h"
#include "engine/sim/sim_fields.h"

namespace dyret::cli {

namespace {

nlohmann::ordered_json fidelityJson(const FidelityReport& r, PhysicsEngine physics) {
  nlohmann::ordered_json json;
  json["source"] = r.source;
  json["robot"] = r.robot;
  json["physics"] = physicsEngineName(physics);
  json["seeds"] = r.seeds;
  json["worst_abs_rel_err"] = r.worst_abs_rel_err;
  json["cells"] = nlohmann::ordered_json::array();
  for (const CellFidelity& c : r.cells) {
    json["cells"].push_back({{"condition", c.condition},
                             {"label", c.label},
                             {"measured",
                              {{"n", c.measured_n},
                               {"mean", c.measured_mean},
                               {"min", c.measured_min},
                               {"max", c.measured_max}}},
                             {"simulated",
                              {{"speeds", c.speeds},
                               {"falls", c.falls},
                               {"mean", c.mean},
                               {"min", c.min},
                               {"max", c.max}}},
                             {"rel_err", c.rel_err},
                             {"spread_ratio", c.spread_ratio},
                             {"stance_speed_m_per_min", c.stance_speed_m_per_min}});
  }
  json["pairs"] = nlohmann::ordered_json::array();
  for (const PairFidelity& p : r.pairs) {
    json["pairs"].push_back({{"condition", p.condition},
                             {"faster", p.faster},
                             {"slower", p.slower},
                             {"measured_ranges_overlap", p.measured_ranges_overlap},
                             {"simulated_same_order", p.simulated_same_order},
                             {"p_value", p.p_value},
                             {"p_holm", p.p_holm},
                             {"significant", p.significant}});
  }
  return json;
}

void printTable(const FidelityReport& r, PhysicsEngine physics) {
  std::printf("robot %s in %s, %d noise seeds per cell; measured: %s\n\n", r.robot.c_str(),
              physicsEngineName(physics).c_str(), r.seeds, r.source.c_str());
  std::printf("%-28s %-15s %-26s %-26s %8s %6s %6s  %s\n", "condition", "cell",
              "measured mean [range]", "simulated mean [range]", "error", "spread", "falls",
              "of stance speed (robot / sim)");
  for (const CellFidelity& c : r.cells) {
    const std::string measured = formatFixed(c.measured_mean, 3) + " [" +
                                 formatFixed(c.measured_min, 3) + ", " +
                                 formatFixed(c.measured_max, 3) + "]";
    const std::string simulated = formatFixed(c.mean, 3) + " [" + formatFixed(c.min, 3) + ", " +
                                  formatFixed(c.max, 3) + "]";
    const auto of_stance = [&c](double speed) {
      return c.stance_speed_m_per_min > 0.0
                 ? formatFixed(100.0 * speed / c.stance_speed_m_per_min, 0) + " %"
                 : std::string("-");
    };
    std::printf("%-28s %-15s %-26s %-26s %7s%% %5sx %3d/%d  %s / %s of %s\n", c.condition.c_str(),
                c.label.c_str(), measured.c_str(), simulated.c_str(),
                formatFixed(100 * c.rel_err, 1).c_str(), formatFixed(c.spread_ratio, 1).c_str(),
                c.falls, int(c.speeds.size()), of_stance(c.measured_mean).c_str(),
                of_stance(c.mean).c_str(), formatFixed(c.stance_speed_m_per_min, 3).c_str());
  }
  std::printf("\n%-28s %-34s %-10s %-10s %9s\n", "condition", "measured order", "ranges",
              "simulated", "MWU+Holm p");
  for (const PairFidelity& p : r.pairs) {
    const std::string order = p.faster + " > " + p.slower;
    std::printf("%-28s %-34s %-10s %-10s %9s%s\n", p.condition.c_str(), order.c_str(),
                p.measured_ranges_overlap ? "overlap" : "apart",
                p.simulated_same_order ? "same" : "REVERSED", formatFixed(p.p_holm, 4).c_str(),
                p.significant ? " *" : "");
  }
  std::printf("\nworst |error| %s %%\n", formatFixed(100 * r.worst_abs_rel_err, 1).c_str());
}

}  // namespace

void registerFidelityCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::string calibration;
    int seeds = 10;
    int threads = 2;
    double time_step_s = SimConfig{}.time_step_s;
    bool deterministic = false;
    bool rotor_inertia = false;
    bool json = false;
    std::string physics = "bullet";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "fidelity",
      "The simulation against measured walks: each cell re-evaluated with several noise seeds "
      "(mean, range, relative error, falls) and, per condition, whether the pairs keep the "
      "measured order (Mann-Whitney U + Holm on the simulated speeds)");
  cmd->add_option("measurements", o->file, "measured walks (format: dyret-measurements/1)")
      ->required();
  cmd->add_option("--seeds", o->seeds, "re-evaluations per cell (2..100)");
  cmd->add_option("--calibration", o->calibration, "calibration file (from calibrate) to apply")
      ->check(nonEmpty());
  cmd->add_option("--threads", o->threads, "evaluation threads (1..256)");
  cmd->add_option("--time-step", o->time_step_s, fieldHelp(*findField(simFields(), "time_step_s")));
  cmd->add_flag("--deterministic", o->deterministic,
                "no evaluation noise (every seed walks alike, so no spread)");
  cmd->add_option("--physics", o->physics,
                  "physics engine: bullet (the default) or mujoco (uncalibrated: calibrations are "
                  "fitted in bullet)");
  cmd->add_flag("--rotor-inertia", o->rotor_inertia, kRotorInertiaHelp);
  cmd->add_flag("--json", o->json, "print JSON (progress goes to stderr)");
  cmd->callback([o] {
    checkRange(o->seeds, 2, 100, "--seeds", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    checkField(o->time_step_s, *findField(simFields(), "time_step_s"), "--time-step");
    // A calibration is refused for another engine whether or not this build has it.
    const auto named = parsePhysicsEngine(o->physics);
    if (named && *named != PhysicsEngine::kBullet && !o->calibration.empty()) {
      throw ConfigError("--calibration: calibrations are fitted in bullet; --physics " +
                        o->physics + " is walked uncalibrated");
    }
    const PhysicsEngine physics = requirePhysicsOption(o->physics, "--physics");
    MeasuredWalks walks = loadMeasurements(o->file);
    const RobotModel model = loadRobotModel(walks.robot.urdfPath());
    EvaluationEnvironment environment;
    environment.sim.time_step_s = o->time_step_s;
    environment.sim.physics = physics;
    environment.noise.enabled = !o->deterministic;
    environment.sim.servo_rotor_inertia = o->rotor_inertia;
    if (!o->calibration.empty()) {
      const Calibration calibration = loadCalibration(o->calibration);
      checkCalibrationRobot(calibration, walks.robot.name, o->calibration);
      for (MeasuredCell& cell : walks.cells) {
        applyCalibration(calibration, cell.surface);
      }
      applyCalibration(calibration, environment.sim);
    }
    const FidelityReport report =
        measureFidelity(model, walks, environment, o->seeds, o->threads,
                        [](const std::string& line) { std::cerr << "fidelity: " << line << "\n"; });
    if (o->json) {
      std::cout << fidelityJson(report, physics).dump(2) << "\n";
    } else {
      printTable(report, physics);
    }
  });
}

}  // namespace dyret::cli
