#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/eval/environment_fields.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/hw/robot_emulator.h"
#include "engine/io/emulator_faults_file.h"
#include "engine/io/surface_file.h"
#include "engine/model/supply_voltage.h"
#include "engine/model/urdf_loader.h"

namespace dyret::cli {

namespace {

std::atomic<bool> g_emulator_stop{false};

void onEmulatorSignal(int) {
  g_emulator_stop = true;
}

/// Written whole to a temporary file and renamed, so a reader never sees half a report.
void writeReport(const std::string& path, const hw::EmulatorStats& stats) {
  if (path.empty())
    return;
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    out << stats.toJson() << "\n";
  }
  std::rename(temporary.c_str(), path.c_str());
}

}  // namespace

void registerRobotEmulatorCommand(CLI::App& app) {
  struct Options {
    std::string faults;
    std::string urdf;
    std::string surface = "lab-carpet";
    bool free_running = false;
    double voltage_v = kNominalSupplyV;
    double actuator_speed = 1.0;
    int pose_port = 0;
    std::string report;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "robot-emulator",
      "An emulated DyRET (Bullet) behind the real byte protocols: servo bus, actuator board and "
      "IMU as pseudo-terminals, the pose stream on localhost; prints their paths as JSON and "
      "serves until Ctrl-C");
  cmd->add_option("--faults", o->faults, "scripted faults (dyret-emulator-faults/1)");
  cmd->add_option("--urdf", o->urdf, "robot description (default: the bundled DyRET)");
  cmd->add_option("--surface", o->surface,
                  "lab-carpet, soft-carpet, concrete, ice, sand, gravel, garage-concrete, "
                  "winter-footpath, grass, or a surface file");
  cmd->add_option("--voltage", o->voltage_v, fieldHelp(environmentField("voltage_v")));
  cmd->add_option("--actuator-speed", o->actuator_speed,
                  "leg-length actuator speed (mm/s, 0.1..100; the robot's is about 1)");
  cmd->add_option("--pose-port", o->pose_port, "TCP port of the pose stream (0: any free one)");
  cmd->add_flag("--free-running", o->free_running,
               "move on the wall clock, each servo after its own goal, the IMU streaming by "
               "itself (default: lockstep, one control period per Goal Position write)");
  cmd->add_option("--report", o->report,
                  "keep a JSON file of the checked commands and fired faults up to date");
  cmd->callback([o] {
    checkField(o->voltage_v, environmentField("voltage_v"), "--voltage");
    checkRange(o->actuator_speed, 0.1, 100.0, "--actuator-speed", "mm/s");
    checkRange(o->pose_port, 0, 65535, "--pose-port", "");
    hw::EmulatorOptions options;
    options.surface = resolveSurface(o->surface);
    options.voltage_v = o->voltage_v;
    options.actuator_speed_mm_per_s = o->actuator_speed;
    options.pose_port = o->pose_port;
    options.free_running = o->free_running;
    if (!o->faults.empty()) {
      options.faults = hw::loadEmulatorFaults(o->faults);
    }
    const RobotModel model =
        loadRobotModel(o->urdf.empty() ? bundledRobotUrdf() : std::filesystem::path(o->urdf));
    hw::RobotEmulator emulator(model, options);
    std::printf(
        "{\"servo_port\": \"%s\", \"board_port\": \"%s\", \"imu_port\": \"%s\", \"pose\": "
        "\"tcp://127.0.0.1:%d\"}\n",
        emulator.servoPort().c_str(), emulator.boardPort().c_str(), emulator.imuPort().c_str(),
        emulator.posePort());
    std::fflush(stdout);
    std::fprintf(stderr,
                 "robot-emulator: serving; evolve against it with\n  dyret-cli evolve CONFIG --out "
                 "RUN.db --backend hardware %s--servo-port %s --board-port %s "
                 "--imu-port %s --pose tcp://127.0.0.1:%d\n",
                 o->free_running ? "" : "--lockstep ", emulator.servoPort().c_str(), emulator.boardPort().c_str(),
                 emulator.imuPort().c_str(), emulator.posePort());
    g_emulator_stop = false;
    std::signal(SIGINT, onEmulatorSignal);
    std::signal(SIGTERM, onEmulatorSignal);
    writeReport(o->report, emulator.stats());
    emulator.run(g_emulator_stop, [&] { writeReport(o->report, emulator.stats()); });
    writeReport(o->report, emulator.stats());
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    std::cerr << "robot-emulator: " << emulator.stats().toJson() << "\n";
  });
}

}  // namespace dyret::cli
