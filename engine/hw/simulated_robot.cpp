#include "engine/hw/simulated_robot.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/eval/fall_rule.h"
#include "engine/eval/physics_factory.h"
#include "engine/kinematics/robot_ik.h"
#include "engine/sim/extension_joints.h"

namespace dyret::hw {

SimulatedRobot::SimulatedRobot(const RobotModel& model, const Surface& surface, double voltage_v,
                               std::uint64_t noise_seed, const LegServos& servos)
    : model_(model), surface_(surface), noise_seed_(noise_seed) {
  config_ = withExtensionJoints(config_);
  config_.voltage_v = voltage_v;
  config_.servos = servos;
  place({});
}

SimulatedRobot::~SimulatedRobot() = default;

double SimulatedRobot::controlPeriodS() const {
  return ticks_.periodS();
}

void SimulatedRobot::place(const std::array<LegAngles, 4>& angles) {
  // The legs keep their lengths, snapped to the goal when within 2 mm (the actuators' dead band
  // plus the sag of a loaded leg), so a placement does not depend on when it happened; the body
  // starts upright on the ground at the origin.
  Morphology current = goal_lengths_;
  if (world_) {
    std::array<LegExtension, 4> legs = world_->state().extensions;
    for (std::size_t l = 0; l < 4; ++l) {
      const LegExtension& goal = goal_lengths_.legs()[l];
      if (std::abs(legs[l].femur_mm - goal.femur_mm) <= 2.0)
        legs[l].femur_mm = goal.femur_mm;
      if (std::abs(legs[l].tibia_mm - goal.tibia_mm) <= 2.0)
        legs[l].tibia_mm = goal.tibia_mm;
    }
    try {
      current = Morphology::perLeg(legs, MorphologyLimits::fromModel(model_));
    } catch (const Error&) {
    }
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(model_, current, angles, 0.002);
  world_ = makePhysicsWorld(model_, current, surface_, 1, config_, base, angles);
  ticks_ = ControlTicks(config_.control_rate_hz, config_.time_step_s);  // its clock starts at 0
  world_->setExtensionTargets(goal_lengths_);
  world_->setTorqueEnabled(torque_on_);
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      if (const auto& s = servo_settings_[std::size_t(l)][std::size_t(j)])
        world_->setServoSettings(l, j, *s);
    }
  }
  sensors_ = std::make_unique<SensorSuite>(config_, noise_seed_);
  sensors_->setRecording(true);  // cleared at every read()
}

void SimulatedRobot::setTorque(bool on) {
  torque_on_ = on;
  world_->setTorqueEnabled(on);
}

void SimulatedRobot::commandLegLengths(const Morphology& morphology) {
  goal_lengths_ = morphology;
  world_->setExtensionTargets(morphology);
}

void SimulatedRobot::setServoSettings(int leg, int joint, const ServoSettings& settings) {
  servo_settings_[std::size_t(leg)][std::size_t(joint)] = settings;
  world_->setServoSettings(leg, joint, settings);
}

void SimulatedRobot::push(const Eigen::Vector3d& force_n) {
  world_->setBasePush(force_n);
}

void SimulatedRobot::commandJoints(const std::array<LegAngles, 4>& goals) {
  world_->setJointTargets(goals);
  const int steps = ticks_.nextTickSteps();
  for (int s = 0; s < steps; ++s) {
    world_->step();
    sensors_->update(world_->state());
  }
}

RobotReading SimulatedRobot::read() {
  const PhysicsState& state = world_->state();
  RobotReading r;
  r.time_s = state.time_s;
  r.power_w = sensors_->powerW();
  for (int l = 0; l < 4; ++l) {
    r.joint_angles[std::size_t(l)] = {state.joints[std::size_t(l)][0].position_rad,
                                      state.joints[std::size_t(l)][1].position_rad,
                                      state.joints[std::size_t(l)][2].position_rad};
    for (int j = 0; j < 3; ++j) {
      r.temperature_c[std::size_t(l * 3 + j)] =
          sensors_->temperaturesC()[std::size_t(l)][std::size_t(j)];
      r.voltage_v[std::size_t(l * 3 + j)] = config_.voltage_v;
    }
    r.leg_length_mm[std::size_t(l)] = state.extensions[std::size_t(l)];
    const LegExtension& goal = goal_lengths_.legs()[std::size_t(l)];
    const auto moving = [](double now, double want) { return std::abs(now - want) > 0.25; };
    r.actuator_status[std::size_t(2 * l)] =
        moving(state.extensions[std::size_t(l)].femur_mm, goal.femur_mm) ? 1 : 0;
    r.actuator_status[std::size_t(2 * l + 1)] =
        moving(state.extensions[std::size_t(l)].tibia_mm, goal.tibia_mm) ? 1 : 0;
  }
  // The period's samples; the recording is cleared so an emulator running for hours stays small.
  r.imu = sensors_->imuSamples();
  r.tilt = tiltSamplesOf(r.imu);  // as the robot: from the IMU, not the simulation's truth
  if (!sensors_->mocapSamples().empty()) {
    r.position_m = sensors_->mocapSamples().back().position_m;
  }
  sensors_->clearRecording();
  return r;
}

}  // namespace dyret::hw
