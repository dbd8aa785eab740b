#include <CLI/CLI.hpp>

#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/io/json_reports.h"
#include "engine/kinematics/leg_kinematics.h"

namespace dyret::cli {

void registerIkCommand(CLI::App& app) {
  struct Options {
    std::string leg;
    std::string target;
    double femur_ext_mm = 0.0;
    double tibia_ext_mm = 0.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* ik = app.add_subcommand(
      "ik",
      "Inverse kinematics of one leg: JSON joint angles (rad) for a foot target (leg frame, "
      "mm: x right, y forward, z up, origin at the coxa axis); {\"reachable\": false} when "
      "the target cannot be reached");
  ik->add_option("--leg", options->leg, "FL, FR, BR or BL")->required();
  ik->add_option("--target", options->target, "X,Y,Z in mm, e.g. -80,0,-485")->required();
  ik->add_option("--femur-ext", options->femur_ext_mm, "femur extension (mm, 0..50)");
  ik->add_option("--tibia-ext", options->tibia_ext_mm, "tibia extension (mm, 0..95)");
  ik->callback([options] {
    const auto leg = parseLeg(options->leg);
    if (!leg) {
      throw ConfigError("--leg: '" + options->leg + "' is not FL, FR, BR or BL");
    }
    const Eigen::Vector3d target = parseVector3(options->target, "--target");
    const MorphologyLimits limits = dyretLimits();
    checkRange(options->femur_ext_mm, limits.femur.min_mm, limits.femur.max_mm, "--femur-ext",
               "mm");
    checkRange(options->tibia_ext_mm, limits.tibia.min_mm, limits.tibia.max_mm, "--tibia-ext",
               "mm");
    const LegGeometry geometry =
        LegGeometry::dyret(LegExtension{options->femur_ext_mm, options->tibia_ext_mm});
    std::cout << ikResultJson(solveLegIk(*leg, target, geometry)) << "\n";
  });
}

}  // namespace dyret::cli
