#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/eval/cross_engine.h"
#include "engine/eval/environment_fields.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/foot_trace.h"
#include "engine/eval/physics_factory.h"
#include "engine/gait/stance_speed.h"
#include "engine/io/calibration_file.h"
#include "engine/io/course_file.h"
#include "engine/io/gait_file.h"
#include "engine/io/gait_robot.h"
#include "engine/io/json_reports.h"
#include "engine/io/morphology_option.h"
#include "engine/io/surface_file.h"
#include "engine/model/supply_voltage.h"
#include "engine/model/urdf_loader.h"
#include "engine/sim/sim_fields.h"

namespace dyret::cli {

namespace {

/// Both engines' walks side by side and how far they disagree.
void printEngineAgreement(const EngineAgreement& a, const std::string& robot, bool json) {
  if (json) {
    std::cout << "{\"bullet\":" << evaluationResultJson(a.bullet)
              << ",\"mujoco\":" << evaluationResultJson(a.mujoco)
              << ",\"speed_difference\":" << formatNumber(a.speed_difference)
              << ",\"stability_difference\":" << formatNumber(a.stability_difference)
              << ",\"disagreement\":" << formatNumber(a.disagreement) << "}\n";
    return;
  }
  std::printf("robot              %s\n", robot.c_str());
  std::printf("                   %-12s %-12s %s\n", "bullet", "mujoco", "difference");
  std::printf("status             %-12s %-12s\n", std::string(statusName(a.bullet.status)).c_str(),
              std::string(statusName(a.mujoco.status)).c_str());
  std::printf("speed (m/min)      %-12s %-12s %s %%\n", formatFixed(a.bullet.speed_m_per_min, 3).c_str(),
              formatFixed(a.mujoco.speed_m_per_min, 3).c_str(),
              formatFixed(100.0 * a.speed_difference, 1).c_str());
  std::printf("stability          %-12s %-12s %s %%\n", formatFixed(a.bullet.stability, 4).c_str(),
              formatFixed(a.mujoco.stability, 4).c_str(),
              formatFixed(100.0 * a.stability_difference, 1).c_str());
  const auto cot = [](const EvaluationResult& r) {
    return r.cost_of_transport ? formatFixed(*r.cost_of_transport, 3) : std::string("-");
  };
  std::printf("cost of transport  %-12s %-12s\n", cot(a.bullet).c_str(), cot(a.mujoco).c_str());
  std::printf("simulated          %-12s %-12s (s of wall time)\n", formatFixed(a.bullet.wall_s, 3).c_str(),
              formatFixed(a.mujoco.wall_s, 3).c_str());
  std::printf("disagreement       %s %%\n", formatFixed(100.0 * a.disagreement, 1).c_str());
}

}  // namespace

void registerEvaluateCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::string robot;
    std::string calibration;
    std::string morphology;
    std::string surface = "lab-carpet";
    std::string course;
    double course_start_m = 0.0;
    double voltage_v = kNominalSupplyV;
    std::string protocol = "p3";
    std::int64_t seed = 1;
    std::int64_t terrain_seed = 1;
    double time_step_s = SimConfig{}.time_step_s;
    bool json = false;
    bool strict_reach = false;
    bool deterministic = false;
    bool sense_terrain = false;
    std::string physics = "bullet";
    std::string servo_drive = "motor";
    bool rotor_inertia = false;
    std::string trace;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "One simulated evaluation of a gait file: walk it by the protocol, print speed, "
      "stability, cost of transport and how the walk ended");
  cmd->add_option("file", o->file, "gait file")->required();
  cmd->add_option("--robot", o->robot,
                  "robot revision: dyret-2018, dyret-2019 or a revision file (default: the gait "
                  "file's robot, else dyret-2019)")
      ->check(nonEmpty());
  cmd->add_option("--calibration", o->calibration, "calibration file (from calibrate) to apply")
      ->check(nonEmpty());
  cmd->add_option("--morphology", o->morphology,
                  "override the file's: short, tall, F,T or F,T x 4")
      ->check(nonEmpty());
  cmd->add_option("--surface", o->surface,
                  "lab-carpet, soft-carpet, concrete, ice, sand, gravel, garage-concrete, "
                  "winter-footpath, grass, or a surface file");
  cmd->add_option("--course", o->course,
                  "walk on a terrain course instead of one surface: a bundled course (mixed, "
                  "mixed-unseen) or a course file (dyret-course/1)")
      ->check(nonEmpty());
  cmd->add_option("--course-start", o->course_start_m,
                  "where on the course the walk starts (m along it, default 0)");
  cmd->add_option("--voltage", o->voltage_v, fieldHelp(environmentField("voltage_v")));
  cmd->add_option("--protocol", o->protocol, "p1, p3, p4 or final");
  cmd->add_option("--seed", o->seed, "sensor noise seed");
  cmd->add_option("--terrain-seed", o->terrain_seed, fieldHelp(environmentField("terrain_seed")));
  cmd->add_option("--time-step", o->time_step_s, fieldHelp(*findField(simFields(), "time_step_s")));
  cmd->add_option("--physics", o->physics,
                  "physics engine: bullet (the default), mujoco, or both (each engine's walk and "
                  "how far they disagree)");
  cmd->add_option("--servo-drive", o->servo_drive,
                  "how Bullet drives the servos: motor (a solver row each, the default) or torque "
                  "(the motor's torque as a joint torque where that is stable, the coxa and femur: "
                  "fewer solver rows, faster)");
  cmd->add_flag("--rotor-inertia", o->rotor_inertia, kRotorInertiaHelp);
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--trace", o->trace,
                  "write the body and the feet at every control period to this CSV (world frame, "
                  "m; contact and ground force per foot) and print how far the feet slid on the "
                  "ground")
      ->check(nonEmpty());
  cmd->add_flag("--deterministic", o->deterministic,
                "no evaluation noise (friction, start pose, servo position; the IMU's noise "
                "stays): the walk depends on the gait alone");
  cmd->add_flag("--strict-reach", o->strict_reach,
                "a gait with any foot target out of reach is invalid (default: as the robot, "
                "such control periods are skipped and the walk goes on)");
  cmd->add_flag("--sense-terrain", o->sense_terrain,
                "the terrain camera and the foot force sensors: print each walk's roughness "
                "(depth-camera plane fit MSE, mm^2) and hardness (front feet's force peaks, N)");
  cmd->callback([o] {
    checkField(o->voltage_v, environmentField("voltage_v"), "--voltage");
    checkField(o->time_step_s, *findField(simFields(), "time_step_s"), "--time-step");
    checkRange(double(o->seed), 0, 9007199254740992.0, "--seed", "");
    checkField(double(o->terrain_seed), environmentField("terrain_seed"), "--terrain-seed");
    const auto protocol = findProtocol(o->protocol);
    if (!protocol) {
      throw ConfigError("--protocol: '" + o->protocol + "' is not p1, p3, p4 or final");
    }
    const bool both_engines = o->physics == "both";
    const PhysicsEngine physics =
        both_engines ? PhysicsEngine::kMujoco : requirePhysicsOption(o->physics, "--physics");
    requirePhysicsEngine(physics, "--physics");
    const Surface surface = resolveSurface(o->surface);
    checkRange(o->course_start_m, -1000.0, 2000.0, "--course-start", "m");
    std::shared_ptr<const Course> course;
    if (!o->course.empty()) {
      course = std::make_shared<const Course>(resolveCourse(o->course, "--course"));
    }
    const GaitFile file = loadGaitFile(o->file);
    const RobotRevision robot = robotForGait(file, o->file, o->robot);
    if (o->sense_terrain) {
      robot.requireTerrainSensors("--sense-terrain");
    }
    const RobotModel model = loadRobotModel(robot.urdfPath());
    const Candidate candidate = robot.candidate(
        file.gait,
        o->morphology.empty() ? gaitMorphologyOn(robot, file, o->file)
                              : parseMorphologyOption(o->morphology, robot.limits),
        file.ground_height);
    EvaluationEnvironment environment;
    robot.applyTo(environment.sim);
    environment.surface = surface;
    environment.course = course;
    environment.course_start_m = o->course_start_m;
    environment.voltage_v = o->voltage_v;
    environment.terrain_seed = static_cast<std::uint64_t>(o->terrain_seed);
    environment.sim.time_step_s = o->time_step_s;
    environment.sim.physics = physics;
    const auto& drive = *findField(simFields(), "servo_drive");
    if (std::find(drive.choices.begin(), drive.choices.end(), o->servo_drive) ==
        drive.choices.end()) {
      throw ConfigError("--servo-drive: '" + excerpt(o->servo_drive) + "' is not motor or torque");
    }
    drive.setChoice(environment.sim, o->servo_drive);
    environment.sim.servo_rotor_inertia = o->rotor_inertia;
    environment.strict_reachability = o->strict_reach;
    environment.noise.enabled = !o->deterministic;
    environment.sense_terrain = o->sense_terrain;
    if (!o->calibration.empty()) {
      const Calibration calibration = loadCalibration(o->calibration);
      checkCalibrationRobot(calibration, robot.name, o->calibration);
      applyCalibration(calibration, environment);
    }
    if (both_engines && !o->trace.empty()) {
      throw ConfigError("--trace: one engine's walk at a time (not with --physics both)");
    }
    if (both_engines) {
      const EngineAgreement agreement = evaluateInBothEngines(
          model, candidate, *protocol, environment, static_cast<std::uint64_t>(o->seed));
      printEngineAgreement(agreement, robot.name, o->json);
      return;
    }
    std::vector<FootTraceRow> trace;
    bool walking = false;
    EvaluationObserver observer;
    EvaluationStageObserver stage_observer;
    if (!o->trace.empty()) {
      observer = [&](const PhysicsWorld& world, const SensorSuite&) {
        trace.push_back(footTraceRow(world, walking));
      };
      stage_observer = [&](ProtocolStage stage, WalkDirection) {
        walking = stage == ProtocolStage::kWalk;
      };
    }
    const EvaluationResult result =
        evaluateInSimulation(model, candidate, *protocol, environment,
                             static_cast<std::uint64_t>(o->seed), observer, stage_observer);
    if (!o->trace.empty()) {
      writeFileAtomically(o->trace, footTraceCsv(trace));
    }
    if (o->json) {
      std::cout << evaluationResultJson(result) << "\n";
      return;
    }
    std::printf("robot              %s\n", robot.name.c_str());
    std::printf("physics            %s\n", physicsEngineName(physics).c_str());
    std::printf("status             %s%s%s\n", std::string(statusName(result.status)).c_str(),
                result.reason.empty() ? "" : ": ", result.reason.c_str());
    std::printf("ended by           %s\n", std::string(walkEndName(result.ended_by)).c_str());
    const double stance_speed =
        stanceSpeedMPerMin(GaitPlanner(candidate.gait, candidate.morphology, candidate.rules()));
    std::printf("speed              %s m/min", formatFixed(result.speed_m_per_min, 3).c_str());
    if (stance_speed > 0.0) {
      std::printf(" (%s %% of the gait's stance speed, %s)",
                  formatFixed(100.0 * result.speed_m_per_min / stance_speed, 0).c_str(),
                  formatFixed(stance_speed, 3).c_str());
    }
    std::printf("\n");
    std::printf("stability          %s\n", formatFixed(result.stability, 4).c_str());
    std::printf("cost of transport  %s\n",
                result.cost_of_transport ? formatFixed(*result.cost_of_transport, 3).c_str() : "-");
    std::printf("distance           %s m in %s s\n", formatFixed(result.distance_m, 3).c_str(),
                formatFixed(result.duration_s, 2).c_str());
    std::printf("energy             %s J\n", formatFixed(result.energy_j, 1).c_str());
    std::printf("max tilt           %s rad\n", formatFixed(result.max_tilt_rad, 3).c_str());
    std::printf("simulated          %lld steps in %s s\n", static_cast<long long>(result.sim_steps),
                formatFixed(result.wall_s, 3).c_str());
    if (result.skipped_periods > 0) {
      std::printf("skipped            %d control periods (a foot target out of reach)\n",
                  result.skipped_periods);
    }
    if (!o->trace.empty()) {
      const StanceSlip slip = stanceSlip(trace);
      std::printf("feet slid          the body's way while on the ground, share of its %s m:",
                  formatFixed(slip.body_travel_m, 3).c_str());
      for (int leg = 0; leg < 4; ++leg) {
        std::printf(" %s %s %%", std::string(legCode(kAllLegs[std::size_t(leg)])).c_str(),
                    formatFixed(100.0 * slip.shareOfTravel(leg), 1).c_str());
      }
      std::printf("\ntrace              %zu control periods in %s\n", trace.size(),
                  o->trace.c_str());
    }
    for (const WalkMeasurement& w : result.walks) {
      if (w.terrain) {
        std::printf("terrain            roughness %s mm^2 (%d of %d frames counted), hardness %s N\n",
                    formatFixed(w.terrain->roughness_mse_mm2, 2).c_str(), w.terrain->frames_counted,
                    w.terrain->frames, formatFixed(w.terrain->hardness, 1).c_str());
      }
    }
  });
}

}  // namespace dyret::cli
