// The host side against the emulated robot over real pseudo-terminals and a TCP pose stream:
// a supervised evaluation walks, scores, repeats bit for bit, and sends nothing outside limits.
#include <gtest/gtest.h>

#include <thread>

#include "engine/eval/protocol.h"
#include "engine/hw/hardware_robot.h"
#include "engine/hw/robot_emulator.h"
#include "engine/hw/supervisor.h"
#include "engine/io/gait_file.h"
#include "engine/io/operator_script.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace dyret::hw {
namespace {

/// An emulator serving on its own thread for the length of a test.
class EmulatorThread {
 public:
  EmulatorThread(const RobotModel& model, std::vector<EmulatorFault> faults = {}) {
    EmulatorOptions options;
    options.actuator_speed_mm_per_s = 25.0;
    options.faults = std::move(faults);
    emulator_ = std::make_unique<RobotEmulator>(model, options);
    thread_ = std::thread([this] { emulator_->run(stop_); });
  }
  ~EmulatorThread() {
    stop_ = true;
    thread_.join();
  }
  HardwarePorts ports() const {
    HardwarePorts p;
    p.servo = emulator_->servoPort();
    p.board = emulator_->boardPort();
    p.imu = emulator_->imuPort();
    p.pose = "tcp://127.0.0.1:" + std::to_string(emulator_->posePort());
    return p;
  }
  const EmulatorStats& stats() const { return emulator_->stats(); }

 private:
  std::unique_ptr<RobotEmulator> emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

Candidate baseGait() {
  const GaitFile file = loadGaitFile(test::gaitPreset("p2-base"));
  Candidate c;
  c.gait = file.gait;
  c.morphology = Morphology::uniform(10.0, 20.0, {});
  return c;
}

SupervisorOptions fastOptions() {
  SupervisorOptions o;
  o.protocol = *findProtocol("p4");
  o.cooldown_poll_s = 0.0;
  return o;
}

TEST(EmulatedRobot, ASupervisedEvaluationWalksScoresAndRepeatsExactly) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model);
  HardwareOptions options;
  options.lockstep = true;
  HardwareRobot robot(model, emulator.ports(), options);
  ScriptedOperator op;
  op.setEcho(false);
  std::vector<std::string> events;
  Supervisor supervisor(robot, model, op, fastOptions(),
                        [&](const std::string& kind, std::int64_t, const std::string& text) {
                          events.push_back(kind + ": " + text);
                        });
  const Candidate c = baseGait();
  const EvaluationResult a = supervisor.evaluate(c, 1);
  const EvaluationResult b = supervisor.evaluate(c, 2);
  ASSERT_EQ(a.status, EvaluationStatus::kOk) << a.reason;
  EXPECT_GT(a.speed_m_per_min, 1.0);
  EXPECT_LT(a.stability, 0.0);
  EXPECT_GT(a.distance_m, 0.1);
  EXPECT_EQ(a.speed_m_per_min, b.speed_m_per_min);
  EXPECT_EQ(a.stability, b.stability);
  EXPECT_EQ(emulator.stats().joint_goals_outside_limits, 0);
  EXPECT_EQ(emulator.stats().joint_goals_too_fast, 0);
  EXPECT_EQ(emulator.stats().leg_lengths_out_of_range, 0);
  EXPECT_EQ(emulator.stats().placements, 2);
  EXPECT_GT(supervisor.gate().counts().clamped_to_limits, 0);  // the P2 gait bends past 1.57 rad
}

}  // namespace
}  // namespace dyret::hw
