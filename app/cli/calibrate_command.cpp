#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/eval/calibration_fit.h"
#include "engine/io/calibration_file.h"
#include "engine/io/measurements_file.h"
#include "engine/model/urdf_loader.h"

namespace dyret::cli {

namespace {

std::vector<CalibrationParameter> parseFitList(const std::string& text) {
  std::vector<CalibrationParameter> list;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    const auto parameter = parseCalibrationParameter(name);
    if (!parameter) {
      throw ConfigError("--fit: '" + excerpt(name) + "' is not one of " +
                        kCalibrationParameterNames);
    }
    list.push_back(*parameter);
  }
  if (list.empty()) {
    throw ConfigError(std::string("--fit: name at least one of ") + kCalibrationParameterNames);
  }
  return list;
}

// Keeps the cells on the named surfaces (comma-separated); every name must have a cell.
void keepCellsOnSurfaces(MeasuredWalks& walks, const std::string& list) {
  std::vector<MeasuredCell> kept;
  for (const std::string& name : splitOnCommas(list)) {
    std::size_t found = 0;
    for (const MeasuredCell& cell : walks.cells) {
      if (cell.surface.name == name) {
        kept.push_back(cell);
        ++found;
      }
    }
    if (found == 0) {
      throw ConfigError("--surfaces: no cell of the measurements is on '" + excerpt(name) + "'");
    }
  }
  walks.cells = std::move(kept);
}

}  // namespace

void registerCalibrateCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::string fit = "friction";
    std::string out;
    int seeds = 3;
    int evaluations = 40;
    int threads = 2;
    std::string surfaces;
    std::string from;
    bool rotor_inertia = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit simulation parameters to measured walks (Nelder-Mead over the named parameters, each "
      "step walking every cell with the same noise seeds) and write them as a calibration file "
      "for evaluate and fidelity --calibration");
  cmd->add_option("measurements", o->file, "measured walks (format: dyret-measurements/1)")
      ->required();
  cmd->add_option("--fit", o->fit,
                  "comma-separated: friction, contact_stiffness (both per surface), "
                  "servo_backlash, servo_friction (gear friction, N m)");
  cmd->add_option("--out", o->out, "calibration file to write (dyret-calibration/1)")->required();
  cmd->add_option("--seeds", o->seeds, "noise seeds per cell at each step (1..20)");
  cmd->add_option("--evaluations", o->evaluations, "loss evaluations of the optimiser (1..10000)");
  cmd->add_option("--threads", o->threads, "evaluation threads (1..256)");
  cmd->add_option("--from", o->from,
                  "start from this calibration's values (refine it); the ones not fitted stay");
  cmd->add_option("--surfaces", o->surfaces,
                  "fit on the cells on these surfaces only (comma-separated, e.g. lab-carpet)");
  cmd->add_flag("--rotor-inertia", o->rotor_inertia,
                std::string(kRotorInertiaHelp) + "; the calibration then says so, and turns it on");
  cmd->callback([o] {
    checkRange(o->seeds, 1, 20, "--seeds", "");
    checkRange(o->evaluations, 1, 10000, "--evaluations", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    CalibrationFitOptions options;
    options.fit = parseFitList(o->fit);
    options.seeds = o->seeds;
    options.max_evaluations = o->evaluations;
    options.threads = o->threads;
    MeasuredWalks walks = loadMeasurements(o->file);
    if (!o->surfaces.empty()) {
      keepCellsOnSurfaces(walks, o->surfaces);
    }
    if (!o->from.empty()) {
      options.start = loadCalibration(o->from);
      checkCalibrationRobot(*options.start, walks.robot.name, o->from);
    }
    const RobotModel model = loadRobotModel(walks.robot.urdfPath());
    EvaluationEnvironment environment;
    environment.noise.enabled = true;
    environment.sim.servo_rotor_inertia = o->rotor_inertia;
    const CalibrationFit fit =
        fitCalibration(model, walks, environment, options,
                       [](const std::string& line) { std::cerr << "calibrate: " << line << "\n"; });
    Calibration calibration = fit.calibration;
    calibration.fitted_on =
        o->surfaces.empty() ? o->file : o->file + " (cells on " + o->surfaces + ")";
    saveCalibration(calibration, o->out);
    std::printf("loss %s -> %s after %d steps; written to %s\n",
                formatFixed(fit.start_loss, 4).c_str(), formatFixed(fit.loss, 4).c_str(),
                fit.objective_evaluations, o->out.c_str());
    std::printf("%s", formatCalibration(calibration).c_str());
    std::printf("check it: dyret-cli fidelity %s --calibration %s\n", o->file.c_str(),
                o->out.c_str());
  });
}

}  // namespace dyret::cli
