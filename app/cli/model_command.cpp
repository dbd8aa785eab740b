#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/io/json_reports.h"
#include "engine/io/morphology_option.h"
#include "engine/model/urdf_loader.h"

namespace dyret::cli {

namespace {

std::string mm(double value_mm) {
  return formatFixed(value_mm, 1);
}

void printModel(const RobotModel& model, const Morphology& morphology, const std::string& source) {
  std::printf("robot        %s\n", model.name().c_str());
  std::printf("file         %s\n", source.c_str());
  std::printf("total mass   %s kg (%zu links, %zu joints)\n",
              formatFixed(model.totalMassKg(), 3).c_str(), model.links().size(),
              model.joints().size());
  std::printf(
      "\nleg  hip position (mm)          joints                                         "
      "ext femur/tibia (mm)  lengths coxa/femur/tibia (mm)\n");
  for (const auto& leg : model.legs()) {
    const auto& ext = morphology.leg(leg.leg);
    const auto name = [&](int joint) {
      return joint >= 0 ? model.joints()[joint].name : std::string("-");
    };
    const std::string hip = "(" + mm(1000 * leg.hip_position_m.x()) + ", " +
                            mm(1000 * leg.hip_position_m.y()) + ", " +
                            mm(1000 * leg.hip_position_m.z()) + ")";
    const std::string joints = name(leg.coxa_joint) + " " + name(leg.femur_joint) + " " +
                               name(leg.tibia_joint) + " " + name(leg.femur_extension_joint) + " " +
                               name(leg.tibia_extension_joint);
    const std::string extension = mm(ext.femur_mm) + " / " + mm(ext.tibia_mm);
    const std::string lengths = mm(leg.lengths.coxa_offset_mm) + " / " +
                                mm(leg.lengths.femur_mm + ext.femur_mm) + " / " +
                                mm(leg.lengths.tibia_mm + ext.tibia_mm);
    std::printf("%-4s %-27s %-46s %-21s %s\n", std::string(legCode(leg.leg)).c_str(), hip.c_str(),
                joints.c_str(), extension.c_str(), lengths.c_str());
  }
  std::printf("\njoint              type        limits                  effort   velocity\n");
  for (const auto& leg : model.legs()) {
    for (int index : {leg.coxa_joint, leg.femur_joint, leg.femur_extension_joint, leg.tibia_joint,
                      leg.tibia_extension_joint}) {
      if (index < 0) {
        continue;
      }
      const Joint& joint = model.joints()[index];
      const bool prismatic = joint.type == Joint::Type::kPrismatic;
      const std::string limits =
          prismatic ? mm(1000 * joint.lower) + " .. " + mm(1000 * joint.upper) + " mm"
                    : formatFixed(joint.lower, 3) + " .. " + formatFixed(joint.upper, 3) + " rad";
      std::printf("%-18s %-11s %-23s %-8s %s\n", joint.name.c_str(),
                  prismatic ? "prismatic" : "revolute", limits.c_str(),
                  (formatFixed(joint.effort, 1) + (prismatic ? " N" : " N m")).c_str(),
                  (prismatic ? formatFixed(1000 * joint.velocity, 2) + " mm/s"
                             : formatFixed(joint.velocity, 3) + " rad/s")
                      .c_str());
    }
  }
}

}  // namespace

void registerModelCommand(CLI::App& app) {
  struct Options {
    std::string urdf;
    std::string morphology = "short";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* model = app.add_subcommand("model", "Robot descriptions (URDF)");
  model->require_subcommand(1);
  CLI::App* show = model->add_subcommand(
      "show", "Print the legs, joints, link lengths at a morphology and total mass of a URDF");
  show->add_option("urdf", options->urdf, "URDF file (default: the bundled DyRET)");
  show->add_option("--morphology", options->morphology,
                   "short, tall, F,T or F,T x 4 legs (FL, FR, BR, BL), mm")
      ->check(nonEmpty());
  show->add_flag("--json", options->json, "print JSON");
  show->callback([options] {
    const std::string source = options->urdf.empty() ? bundledRobotUrdf().string() : options->urdf;
    const RobotModel robot = loadRobotModel(source);
    const Morphology morphology = parseMorphologyOption(
        options->morphology, MorphologyLimits::fromModel(robot), "--morphology");
    if (options->json) {
      std::cout << robotModelJson(robot, morphology, source) << "\n";
    } else {
      printModel(robot, morphology, source);
    }
  });
}

}  // namespace dyret::cli
