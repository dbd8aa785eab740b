#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/eval/environment_fields.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/gait/gait_fields.h"
#include "engine/gait/gait_planner.h"
#include "engine/io/gait_file.h"
#include "engine/io/json_reports.h"
#include "engine/io/gait_robot.h"
#include "engine/io/morphology_option.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/model/supply_voltage.h"

namespace dyret::cli {

namespace {

Morphology morphologyFor(const GaitFile& file, const std::string& file_name,
                         const RobotRevision& robot, const std::string& option) {
  return option.empty() ? gaitMorphologyOn(robot, file, file_name)
                        : parseMorphologyOption(option, robot.limits, "--morphology");
}

constexpr const char* kRobotHelp =
    "robot revision whose controller rules apply (ground height, rear-leg offset): dyret-2018, "
    "dyret-2019 or a revision file (default: the gait file's robot, else dyret-2019)";

void printGait(const GaitFile& file, const RobotRevision& robot, const Morphology& morphology,
               const GaitAnalysis& analysis, const std::string& source) {
  std::printf("gait file      %s\n", source.c_str());
  std::printf("robot          %s\n", robot.name.c_str());
  std::printf("controller     %s\n", std::string(controllerName(file.gait)).c_str());
  const auto& fields = gaitFields(file.gait);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    std::printf("  %-24s %12s %s\n", fields[i].path().c_str(),
                formatNumber(gaitFieldValue(file.gait, i)).c_str(),
                std::string(fields[i].unit).c_str());
  }
  std::printf("morphology     femur / tibia extension (mm)\n");
  const GaitPlanner planner(file.gait, morphology,
                            robot.candidate(file.gait, morphology, file.ground_height).rules());
  for (Leg leg : kAllLegs) {
    std::printf("  %-3s %8s / %-8s ground height %s mm\n", std::string(legCode(leg)).c_str(),
                formatNumber(morphology.leg(leg).femur_mm).c_str(),
                formatNumber(morphology.leg(leg).tibia_mm).c_str(),
                formatFixed(planner.groundHeightMm(leg), 1).c_str());
  }
  const auto order = liftOrder(liftDuration(file.gait), WalkDirection::kForward);
  std::printf("lift order     %s %s %s %s\n", std::string(legCode(order.legs[0])).c_str(),
              std::string(legCode(order.legs[1])).c_str(),
              std::string(legCode(order.legs[2])).c_str(),
              std::string(legCode(order.legs[3])).c_str());
  if (file.provenance) {
    std::printf(
        "provenance     run %s, individual %s\n", file.provenance->run.c_str(),
        file.provenance->individual ? std::to_string(*file.provenance->individual).c_str() : "-");
  }

  std::printf("\nanalysis (one period, %d samples, %s V)\n", analysis.samples,
              formatNumber(analysis.voltage_v).c_str());
  std::printf("  theoretical speed  %s m/min (cap %s m/min): %s\n",
              formatFixed(analysis.theoretical_speed_m_per_min, 3).c_str(),
              formatNumber(analysis.speed_cap_m_per_min).c_str(),
              analysis.within_speed_cap ? "ok" : "OVER THE CAP");
  std::printf("  stance speed       %s m/min (the body's if no foot slipped)\n",
              formatFixed(analysis.stance_speed_m_per_min, 3).c_str());
  if (analysis.reachable) {
    std::printf("  reachability       every foot target reachable\n");
  } else {
    const auto& u = *analysis.first_unreachable;
    std::printf(
        "  reachability       UNREACHABLE at %d samples; first: leg %s at phase %s, "
        "target (%s, %s, %s) mm, %s\n",
        analysis.unreachable_samples, std::string(legCode(u.leg)).c_str(),
        formatFixed(u.gait_phase, 3).c_str(), formatFixed(u.target_mm.x(), 1).c_str(),
        formatFixed(u.target_mm.y(), 1).c_str(), formatFixed(u.target_mm.z(), 1).c_str(),
        std::string(ikStatusName(u.status)).c_str());
  }
  if (analysis.within_joint_limits) {
    std::printf("  joint limits       within +-%s rad\n",
                formatNumber(analysis.joint_limit_rad).c_str());
  } else {
    std::printf(
        "  joint limits       beyond +-%s rad at %d samples (peak |angle| coxa %s, femur %s, "
        "tibia %s rad)\n",
        formatNumber(analysis.joint_limit_rad).c_str(), analysis.joint_limit_samples,
        formatFixed(analysis.peak_abs_angle_rad[0], 3).c_str(),
        formatFixed(analysis.peak_abs_angle_rad[1], 3).c_str(),
        formatFixed(analysis.peak_abs_angle_rad[2], 3).c_str());
  }
  const char* names[3] = {"coxa", "femur", "tibia"};
  for (int j = 0; j < 3; ++j) {
    const double peak = analysis.peak_rpm[j];
    const char* verdict = peak > analysis.servo_limit_rpm[j] ? "BEYOND THE SERVO"
                          : peak > analysis.guideline_rpm    ? "over the guideline"
                                                             : "ok";
    std::printf("  peak %-6s speed  %7s rpm (guideline %s, servo no-load %s rpm): %s\n", names[j],
                formatFixed(peak, 1).c_str(), formatNumber(analysis.guideline_rpm).c_str(),
                formatFixed(analysis.servo_limit_rpm[j], 1).c_str(), verdict);
  }
  std::printf("  feasible           %s\n", analysis.feasible() ? "yes" : "no");
}

std::string fixedOrNan(double value, int decimals) {
  return std::isfinite(value) ? formatFixed(value, decimals) : "nan";
}

}  // namespace

void registerGaitCommands(CLI::App& app) {
  CLI::App* gait = app.add_subcommand("gait", "Gait parameter files");
  gait->require_subcommand(1);

  // gait show
  struct ShowOptions {
    std::string file;
    std::string morphology;
    std::string robot;
    double voltage_v = kNominalSupplyV;
    int samples = 1000;
    bool json = false;
  };
  auto show_options = std::make_shared<ShowOptions>();
  CLI::App* show = gait->add_subcommand(
      "show",
      "Validate a gait file; print its parameters and analysis (theoretical speed, "
      "reachability, peak joint speeds against the limits)");
  show->add_option("file", show_options->file, "gait file (YAML, JSON or DyRET ROS)")->required();
  show->add_option("--morphology", show_options->morphology,
                   "override the file's: short, tall, F,T or F,T x 4 (FL, FR, BR, BL)")
      ->check(nonEmpty());
  show->add_option("--robot", show_options->robot, kRobotHelp)->check(nonEmpty());
  show->add_option("--voltage", show_options->voltage_v, fieldHelp(environmentField("voltage_v")));
  show->add_option("--samples", show_options->samples,
                   "samples per period for reachability and joint limits (8..100000); joint "
                   "speeds are always between poses at 50 Hz");
  show->add_flag("--json", show_options->json, "print the analysis as JSON");
  show->callback([show_options] {
    checkField(show_options->voltage_v, environmentField("voltage_v"), "--voltage");
    checkRange(show_options->samples, 8, 100000, "--samples", "");
    const GaitFile file = loadGaitFile(show_options->file, dyretLimits());
    const RobotRevision robot = robotForGait(file, show_options->file, show_options->robot);
    const Morphology morphology =
        morphologyFor(file, show_options->file, robot, show_options->morphology);
    const GaitPlanner planner(file.gait, morphology,
                              robot.candidate(file.gait, morphology, file.ground_height).rules());
    const GaitAnalysis analysis =
        analyzeGait(planner, dyretLegGeometries(morphology), show_options->voltage_v,
                    show_options->samples, LegJointLimits{}, robot.servos);
    if (show_options->json) {
      std::cout << gaitAnalysisJson(analysis) << "\n";
    } else {
      printGait(file, robot, morphology, analysis, show_options->file);
    }
  });

  // gait trajectory
  struct TrajectoryOptions {
    std::string file;
    std::string morphology;
    std::string robot;
    int samples = 100;
  };
  auto trajectory_options = std::make_shared<TrajectoryOptions>();
  CLI::App* trajectory = gait->add_subcommand(
      "trajectory",
      "CSV of the foot targets (leg frame, mm; wag included) and their IK angles "
      "(rad; nan where unreachable) at N evenly spaced gait phases");
  trajectory->add_option("file", trajectory_options->file, "gait file")->required();
  trajectory->add_option("--samples", trajectory_options->samples, "phases in [0, 1) (1..100000)");
  trajectory->add_option("--robot", trajectory_options->robot, kRobotHelp)->check(nonEmpty());
  trajectory->add_option("--morphology", trajectory_options->morphology,
                         "override the file's: short, tall, F,T or F,T x 4")
      ->check(nonEmpty());
  trajectory->callback([trajectory_options] {
    checkRange(trajectory_options->samples, 1, 100000, "--samples", "");
    const GaitFile file = loadGaitFile(trajectory_options->file, dyretLimits());
    const RobotRevision robot =
        robotForGait(file, trajectory_options->file, trajectory_options->robot);
    const Morphology morphology =
        morphologyFor(file, trajectory_options->file, robot, trajectory_options->morphology);
    const GaitPlanner planner(file.gait, morphology,
                              robot.candidate(file.gait, morphology, file.ground_height).rules());
    const auto legs = dyretLegGeometries(morphology);
    std::string out = "phase,leg,x_mm,y_mm,z_mm,coxa_rad,femur_rad,tibia_rad\n";
    const int n = trajectory_options->samples;
    for (int i = 0; i < n; ++i) {
      const double phase = double(i) / n;
      for (Leg leg : kAllLegs) {
        const Eigen::Vector3d p = planner.footTarget(leg, phase);
        const IkResult ik = solveLegIk(leg, p, legs[legIndex(leg)]);
        const double nan = std::nan("");
        out += formatNumber(phase) + "," + std::string(legCode(leg)) + "," + formatFixed(p.x(), 4) +
               "," + formatFixed(p.y(), 4) + "," + formatFixed(p.z(), 4) + "," +
               fixedOrNan(ik.reachable() ? ik.angles.coxa_rad : nan, 6) + "," +
               fixedOrNan(ik.reachable() ? ik.angles.femur_rad : nan, 6) + "," +
               fixedOrNan(ik.reachable() ? ik.angles.tibia_rad : nan, 6) + "\n";
      }
    }
    std::cout << out;
  });

  // gait convert
  struct ConvertOptions {
    std::string file;
    std::string to;
    std::string out;
  };
  auto convert_options = std::make_shared<ConvertOptions>();
  CLI::App* convert =
      gait->add_subcommand("convert",
                           "Convert a gait file between YAML, JSON and the DyRET robot's ROS gait "
                           "configuration");
  convert->add_option("file", convert_options->file, "gait file")->required();
  convert->add_option("--to", convert_options->to, "yaml, json or dyret-ros")->required();
  convert->add_option("--out", convert_options->out, "write here instead of standard output");
  convert->callback([convert_options] {
    const GaitFormat format = requireGaitFormat(convert_options->to);
    const GaitFile file = loadGaitFile(convert_options->file, dyretLimits());
    if (convert_options->out.empty()) {
      std::cout << formatGaitFile(file, format);
    } else {
      saveGaitFile(file, convert_options->out, format);
    }
  });
}

}  // namespace dyret::cli
