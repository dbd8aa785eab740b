#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "engine/robot_run/hardware_backend.h"
#include "engine/store/run_session.h"

namespace CLI {
class App;
}

namespace dyret::cli {

/// `--backend hardware` and the robot's ports, shared by evolve and resume.
struct HardwareCliOptions {
  std::string backend{"simulation"};
  std::string servo_port, board_port, imu_port, pose, operator_script;
  bool lockstep{false};
  double overheat_c{70.0};
  double cooldown_c{50.0};
  bool hold_after_fall{false};

  void addTo(CLI::App& command);
  bool hardware() const { return backend == "hardware"; }
  /// Checks the options (exit 2 naming the option) and makes the supervised backend's factory;
  /// `created` receives the backend so its events can be pointed at the run store.
  BackendFactory factory(const std::atomic<bool>* emergency_stop,
                         hw::SupervisedRobotBackend** created) const;
};

}  // namespace dyret::cli
