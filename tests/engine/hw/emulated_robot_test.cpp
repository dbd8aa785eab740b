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
#include "tests/support/emulator_thread.h"
#include "tests/support/test_paths.h"

namespace dyret::hw {
namespace {

using test::EmulatorThread;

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
                        [&](EventKind kind, std::int64_t, const std::string& text) {
                          events.push_back(std::string(eventKindName(kind)) + ": " + text);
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
  const EmulatorStats& stats = emulator.stopAndStats();
  EXPECT_EQ(stats.joint_goals_outside_limits, 0);
  EXPECT_EQ(stats.joint_goals_too_fast, 0);
  EXPECT_EQ(stats.leg_lengths_out_of_range, 0);
  // Torque on at the first attempt, then once per walk at the start line.
  EXPECT_EQ(stats.placements, 3);
  EXPECT_GT(supervisor.gate().counts().clamped_to_limits, 0);  // the P2 gait bends past 1.57 rad
}

}  // namespace
}  // namespace dyret::hw

namespace dyret::hw {
namespace {

struct FaultCase {
  const char* name;
  EmulatorFault fault;
  std::vector<std::string> expected_events;  ///< in this order, among the others
};

/// Runs one supervised evaluation against an emulator with `faults`; returns its result and the
/// kinds of the events recorded.
EvaluationResult superviseOnce(const std::vector<EmulatorFault>& faults,
                               std::vector<std::string>& kinds, const char* script = nullptr,
                               EmulatorStats* stats = nullptr) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model, faults);
  HardwareOptions options;
  options.lockstep = true;
  HardwareRobot robot(model, emulator.ports(), options);
  ScriptedOperator op = script ? ScriptedOperator::parse(script, "script") : ScriptedOperator();
  op.setEcho(false);
  Supervisor supervisor(
      robot, model, op, fastOptions(),
      [&](EventKind kind, std::int64_t, const std::string&) { kinds.emplace_back(eventKindName(kind)); });
  const EvaluationResult result = supervisor.evaluate(baseGait(), 1);
  if (stats)
    *stats = emulator.stopAndStats();
  return result;
}

bool containsInOrder(const std::vector<std::string>& all, const std::vector<std::string>& want) {
  std::size_t next = 0;
  for (const auto& k : all) {
    if (next < want.size() && k == want[next])
      ++next;
  }
  return next == want.size();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += x + " ";
  return s;
}

TEST(EmulatedRobot, EveryFaultPausesRecoversAndTheRetryEqualsAFaultFreeWalk) {
  std::vector<std::string> clean_events;
  const EvaluationResult clean = superviseOnce({}, clean_events);
  ASSERT_EQ(clean.status, EvaluationStatus::kOk);
  using K = EmulatorFault::Kind;
  const FaultCase cases[] = {
      {"fall", {K::kFall, 1}, {"attempt", "fall", "retry", "attempt", "scored"}},
      {"overheat",
       {K::kOverheat, 1, 4, 75.0},
       {"attempt", "invalid", "cooldown", "retry", "scored"}},
      {"link drop",
       {K::kLinkDrop, 1, 4, 75.0, 1.0},
       {"attempt", "pause", "link_restored", "retry", "scored"}},
      {"hardware error",
       {K::kHardwareError, 1, 7, 75.0, 3.0, 1, 0x20},
       {"attempt", "pause", "servos_rebooted", "retry", "scored"}},
      {"stuck actuator",
       {K::kStuckActuator, 1, 4, 75.0, 3.0, 3},
       {"attempt", "pause", "retry", "scored"}},
  };
  for (const FaultCase& c : cases) {
    std::vector<std::string> kinds;
    EmulatorStats stats;
    const EvaluationResult r = superviseOnce({c.fault}, kinds, nullptr, &stats);
    EXPECT_EQ(stats.faults_fired.size(), 1U) << c.name;
    EXPECT_TRUE(containsInOrder(kinds, c.expected_events)) << c.name << ": " << joined(kinds);
    ASSERT_EQ(r.status, EvaluationStatus::kOk) << c.name << ": " << r.reason;
    EXPECT_EQ(r.speed_m_per_min, clean.speed_m_per_min) << c.name;
    EXPECT_EQ(r.stability, clean.stability) << c.name;
    EXPECT_EQ(stats.joint_goals_outside_limits + stats.joint_goals_too_fast +
                  stats.leg_lengths_out_of_range + stats.commands_before_homing,
              0)
        << c.name << ": " << stats.toJson();
  }
}

TEST(EmulatedRobot, TheOperatorMayScoreAFallOrDiscardIt) {
  std::vector<std::string> kinds;
  const EvaluationResult fallen = superviseOnce({{EmulatorFault::Kind::kFall, 1}}, kinds,
                                                "format: dyret-operator/1\nafter_fall: fallen\n");
  EXPECT_EQ(fallen.status, EvaluationStatus::kFell);
  EXPECT_EQ(fallen.stability, -1.0);
  EXPECT_EQ(fallen.speed_m_per_min, 0.0);
  EXPECT_TRUE(containsInOrder(kinds, {"fall", "scored_fallen"})) << joined(kinds);
  kinds.clear();
  const EvaluationResult discarded =
      superviseOnce({{EmulatorFault::Kind::kFall, 1}}, kinds,
                    "format: dyret-operator/1\nafter_fall: [discard]\n");
  EXPECT_EQ(discarded.status, EvaluationStatus::kInvalid);
  EXPECT_NE(discarded.reason.find("discarded by the operator"), std::string::npos);
}

TEST(EmulatedRobot, TheEmergencyStopTurnsTorqueOffAndStopsTheRun) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model);
  HardwareOptions options;
  options.lockstep = true;
  HardwareRobot robot(model, emulator.ports(), options);
  ScriptedOperator op;
  op.setEcho(false);
  std::atomic<bool> estop{true};
  std::vector<std::string> kinds;
  Supervisor supervisor(
      robot, model, op, fastOptions(),
      [&](EventKind kind, std::int64_t, const std::string&) { kinds.emplace_back(eventKindName(kind)); },
      &estop);
  EXPECT_THROW(supervisor.evaluate(baseGait(), 1), SupervisorStopped);
  EXPECT_EQ(kinds.back(), "emergency_stop");
}

}  // namespace
}  // namespace dyret::hw

#include "engine/hw/robot_pose_scene.h"

namespace dyret::hw {
namespace {

TEST(RobotPoseScene, TheViewShowsTheMeasuredLegsTiltAndPlace) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  RobotReading r;
  r.leg_length_mm.fill({20.0, 60.0});
  for (LegAngles& a : r.joint_angles)
    a = {0.1, 0.4, -0.9};
  ImuSample tilted;
  tilted.attitude.roll_rad = 0.2;
  r.imu.push_back(tilted);
  r.position_m = Eigen::Vector3d(0.3, 1.2, 0.4);
  const SceneSnapshot scene = sceneOfReading(model, r);
  EXPECT_FALSE(scene.shapes.empty());
  EXPECT_NEAR(scene.base_pose.translation().y(), 1.2, 1e-5);  // Bullet is single precision
  r.imu.clear();
  const SceneSnapshot straight = sceneOfReading(model, r);
  EXPECT_GT((scene.base_pose.linear() - straight.base_pose.linear()).norm(), 0.1);
  r.leg_length_mm.fill({0.0, 0.0});
  const SceneSnapshot short_legs = sceneOfReading(model, r);
  EXPECT_LT(short_legs.base_pose.translation().z(), straight.base_pose.translation().z());
}

}  // namespace
}  // namespace dyret::hw
