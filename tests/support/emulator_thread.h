// The emulated robot serving on its own thread for the length of a test.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/hw/hardware_robot.h"
#include "engine/hw/robot_emulator.h"

namespace dyret::test {

class EmulatorThread {
 public:
  explicit EmulatorThread(const RobotModel& model, std::vector<hw::EmulatorFault> faults = {})
      : EmulatorThread(model, quickRehearsal(std::move(faults))) {}
  EmulatorThread(const RobotModel& model, hw::EmulatorOptions options) {
    emulator_ = std::make_unique<hw::RobotEmulator>(model, options);
    thread_ = std::thread([this] { emulator_->run(stop_); });
  }
  static hw::EmulatorOptions quickRehearsal(std::vector<hw::EmulatorFault> faults = {}) {
    hw::EmulatorOptions options;
    options.actuator_speed_mm_per_s = 25.0;  // a quick rehearsal (the robot's is about 1)
    options.faults = std::move(faults);
    return options;
  }
  ~EmulatorThread() { stop(); }
  EmulatorThread(const EmulatorThread&) = delete;
  EmulatorThread& operator=(const EmulatorThread&) = delete;

  hw::HardwarePorts ports() const {
    hw::HardwarePorts p;
    p.servo = emulator_->servoPort();
    p.board = emulator_->boardPort();
    p.imu = emulator_->imuPort();
    p.pose = "tcp://127.0.0.1:" + std::to_string(emulator_->posePort());
    return p;
  }
  /// The emulated servos' control tables, once stopped.
  const hw::EmulatedServoBus& stoppedServos() {
    stop();
    return emulator_->servos();
  }
  /// Stops serving (the emulator's thread writes the stats), then they can be read.
  const hw::EmulatorStats& stopAndStats() {
    stop();
    return emulator_->stats();
  }

 private:
  void stop() {
    stop_ = true;
    if (thread_.joinable())
      thread_.join();
  }

  std::unique_ptr<hw::RobotEmulator> emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace dyret::test
