#include "app/cli/hardware_options.h"

#include <CLI/CLI.hpp>

#include "app/cli/cli_support.h"
#include "app/cli/terminal_operator.h"
#include "engine/core/error.h"
#include "engine/hw/hardware_robot.h"
#include "engine/io/operator_script.h"

namespace dyret::cli {

void HardwareCliOptions::addTo(CLI::App& command) {
  command.add_option("--backend", backend, "simulation (default) or hardware");
  command.add_option("--servo-port", servo_port, "Dynamixel bus: serial device or tcp://HOST:PORT");
  command.add_option("--board-port", board_port, "actuator board (rosserial): serial device");
  command.add_option("--imu-port", imu_port, "Xsens IMU: serial device");
  command.add_option("--pose", pose,
                     "tcp://HOST:PORT of a pose stream; without it the operator measures");
  command.add_option("--operator-script", operator_script,
                     "answers to the operator's prompts (dyret-operator/1); default: the terminal");
  command.add_option("--overheat-c", overheat_c,
                     "a servo above this invalidates the attempt (C, 40..80; default 70)");
  command.add_option("--cooldown-c", cooldown_c,
                     "then rest limp until every servo is below this (C, 20..70; default 50)");
  command.add_flag("--hold-after-fall", hold_after_fall,
                   "hold the last pose after a fall instead of going limp");
  command.add_flag("--lockstep", lockstep,
                   "step with an emulated robot (dyret-cli robot-emulator) instead of real time");
}

BackendFactory HardwareCliOptions::factory(const std::atomic<bool>* emergency_stop,
                                           hw::SupervisedRobotBackend** created) const {
  if (backend != "simulation" && backend != "hardware") {
    throw ConfigError("--backend: '" + backend + "' is not simulation or hardware");
  }
  if (!hardware()) {
    for (const auto* o : {&servo_port, &board_port, &imu_port, &pose, &operator_script}) {
      if (!o->empty()) {
        throw ConfigError(
            "--servo-port/--board-port/--imu-port/--pose/--operator-script need "
            "--backend hardware");
      }
    }
    return {};
  }
  for (const auto& [value, name] :
       {std::pair{&servo_port, "--servo-port"}, std::pair{&board_port, "--board-port"},
        std::pair{&imu_port, "--imu-port"}}) {
    if (value->empty()) {
      throw ConfigError(std::string(name) + ": required with --backend hardware");
    }
  }
  checkRange(overheat_c, 40.0, 80.0, "--overheat-c", "C");
  checkRange(cooldown_c, 20.0, 70.0, "--cooldown-c", "C");
  if (cooldown_c >= overheat_c) {
    throw ConfigError("--cooldown-c: " + std::to_string(int(cooldown_c)) +
                      " C must be below --overheat-c (" + std::to_string(int(overheat_c)) + " C)");
  }
  if (!pose.empty() && pose.rfind("tcp://", 0) != 0) {
    throw ConfigError("--pose: '" + pose + "' is not tcp://HOST:PORT");
  }
  // Read the script now, so a bad one is reported before any device is touched.
  std::shared_ptr<hw::ScriptedOperator> script;
  if (!operator_script.empty()) {
    script = std::make_shared<hw::ScriptedOperator>(hw::ScriptedOperator::load(operator_script));
  }
  const HardwareCliOptions self = *this;
  return [self, script, emergency_stop, created](
             const ExperimentConfig& config,
             const RobotModel& model) -> std::unique_ptr<EvaluationBackend> {
    if (config.isTestProblem()) {
      throw ConfigError("--backend hardware: a " + config.problem + " run has no robot");
    }
    hw::HardwarePorts ports;
    ports.servo = self.servo_port;
    ports.board = self.board_port;
    ports.imu = self.imu_port;
    ports.pose = self.pose;
    hw::HardwareOptions options;
    options.lockstep = self.lockstep;
    std::unique_ptr<hw::Operator> op;
    if (script) {
      op = std::make_unique<hw::ScriptedOperator>(*script);
    } else {
      op = std::make_unique<TerminalOperator>();
    }
    const hw::SupervisorSettings settings{self.overheat_c, self.cooldown_c, !self.hold_after_fall};
    auto supervised = hw::SupervisedRobotBackend::connect(config, model, ports, options,
                                                          std::move(op), emergency_stop, settings);
    if (created)
      *created = supervised.get();
    return supervised;
  };
}

}  // namespace dyret::cli
