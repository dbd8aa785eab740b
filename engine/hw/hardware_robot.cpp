#include "engine/hw/hardware_robot.h"

#include <cmath>
#include <numbers>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/eval/fall_rule.h"
#include "engine/hw/safety_gates.h"
#include "engine/model/dyret_servo_gains.h"

namespace dyret::hw {

namespace {

/// Servos in leg order (coxa, femur, tibia) as the legs' joint angles.
std::array<LegAngles, 4> anglesOf(const std::array<mx::ServoState, ServoBus::kServos>& states) {
  std::array<LegAngles, 4> angles{};
  for (std::size_t l = 0; l < 4; ++l) {
    angles[l] = {states[l * 3].position_rad, states[l * 3 + 1].position_rad,
                 states[l * 3 + 2].position_rad};
  }
  return angles;
}

}  // namespace

HardwareRobot::HardwareRobot(const RobotModel& model, HardwarePorts ports, HardwareOptions options)
    : model_(model), ports_(std::move(ports)), options_(options) {
  openAll();
}

HardwareRobot::~HardwareRobot() {
  try {
    if (bus_)
      bus_->setTorque(false);
    if (board_)
      board_->disconnect();
  } catch (const Error&) {
  }
}

void HardwareRobot::openAll() {
  servo_link_ = openLink(ports_.servo, ports_.servo_baud);
  board_link_ = openLink(ports_.board, ports_.board_baud);
  imu_link_ = openLink(ports_.imu, ports_.imu_baud);
  ServoBus::Options bus_options;
  bus_options.reply_timeout_ms = std::max(10, options_.device_timeout_ms / 3);
  bus_ = std::make_unique<ServoBus>(*servo_link_, bus_options);
  for (std::uint8_t id = 0; id < ServoBus::kServos; ++id) {
    const std::uint16_t model_number = bus_->ping(id);
    if (model_number != mx::kModelMx106 && model_number != mx::kModelMx64) {
      throw HardwareError(ports_.servo + ": servo " + std::to_string(id) + " is model " +
                          std::to_string(model_number) + ", not an MX-64 or MX-106 (2.0)");
    }
  }
  // As the robot's node at start-up: writes are not answered, then the position gains.
  bus_->setStatusReturnLevel(1);
  bus_->writePositionGains();
  board_ = std::make_unique<ActuatorBoard>(*board_link_);
  board_->connect(std::max(1000, options_.device_timeout_ms * 10));
  imu_ = std::make_unique<ImuClient>(*imu_link_);
  imu_->configure(100, std::max(1000, options_.device_timeout_ms * 5));
  if (!ports_.pose.empty()) {
    pose_link_ = openLink(ports_.pose, 0);
  }
  homeLegs();
  drainPeriodData();
  period_pending_ = false;
  next_period_ = std::chrono::steady_clock::now();
}

void HardwareRobot::homeLegs() {
  // The board takes length commands only once homed: drive every actuator to its limit switch
  // (about 1 mm/s on the robot) and wait until all rest at zero.
  board_->home();
  // An emulator's clock runs on goal writes: while its legs retract, the joints hold where they
  // are, through the same gate as every other command (limits, speed).
  std::optional<CommandGate> hold;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(150);
  while (std::chrono::steady_clock::now() < deadline) {
    board_->poll(options_.lockstep ? 5 : 50);
    if (board_->stateIsAfterCommand()) {
      const auto& s = *board_->state();
      bool home = true;
      for (int i = 0; i < 8; ++i) {
        home = home && s.status[i] == rosserial::kResting && std::abs(s.position_mm[i]) < 1.0;
      }
      if (home)
        return;
    }
    if (options_.lockstep) {
      RobotReading r;
      std::array<mx::ServoState, ServoBus::kServos> states{};
      bus_->readStates(states, r.servo_error);
      const std::array<LegAngles, 4> measured = anglesOf(states);
      if (!hold) {
        hold.emplace(model_, 11.1, options_.control_period_s);  // the slowest servo speed
        hold->start(measured);
      }
      commandJoints(hold->filter(measured));
      // Take the period's IMU samples and pose off the links, or the emulator's writes back up.
      RobotReading period;
      waitForPeriodData(period);
      if (!period.imu.empty()) {
        newest_imu_s_ = std::max(newest_imu_s_, period.imu.back().time_s);
      }
      period_pending_ = false;
    }
  }
  throw HardwareError(ports_.board + ": the leg-length actuators did not reach home within 150 s");
}

void HardwareRobot::drainPeriodData() {
  // What already came is the start of the clock, not the next period's.
  for (bool more = true; more;) {
    more = false;
    for (const auto& d : imu_->poll(20)) {
      newest_imu_s_ = std::max(newest_imu_s_, imuSampleOf(d).time_s);
      more = true;
    }
    if (pose_link_) {
      Bytes text;
      more = pose_link_->read(text, 0) > 0 || more;
      pose_parser_.feed(std::string(text.begin(), text.end()));
      while (auto p = pose_parser_.next())
        last_pose_ = *p;
    }
  }
}

void HardwareRobot::setTorque(bool on) {
  bus_->setTorque(on);
}

void HardwareRobot::commandLegLengths(const Morphology& m) {
  // Every attempt starts here: after a restart's slow profile, walking speed again.
  if (profile_velocity_ != kWalkingProfileVelocity) {
    bus_->setProfileVelocity(kWalkingProfileVelocity);
    profile_velocity_ = kWalkingProfileVelocity;
  }
  // Morphology keeps lengths within the model's limits; the clamp is the board's own 50/95 mm.
  std::vector<float> lengths;
  for (const LegExtension& leg : m.legs()) {
    lengths.push_back(float(std::clamp(leg.femur_mm, 0.0, 50.0)));
    lengths.push_back(float(std::clamp(leg.tibia_mm, 0.0, 95.0)));
  }
  board_->command(lengths);
}

void HardwareRobot::commandJoints(const std::array<LegAngles, 4>& goals) {
  std::array<std::int32_t, ServoBus::kServos> raw{};
  for (std::size_t l = 0; l < 4; ++l) {
    raw[l * 3 + 0] = mx::angleToRaw(goals[l].coxa_rad);
    raw[l * 3 + 1] = mx::angleToRaw(goals[l].femur_rad);
    raw[l * 3 + 2] = mx::angleToRaw(goals[l].tibia_rad);
  }
  if (!options_.lockstep) {
    // Real time: one write per period.
    std::this_thread::sleep_until(next_period_);
    next_period_ += std::chrono::microseconds(long(options_.control_period_s * 1e6));
    if (std::chrono::steady_clock::now() > next_period_) {
      next_period_ = std::chrono::steady_clock::now();
    }
  }
  bus_->writeGoals(raw);
  period_pending_ = true;
}

void HardwareRobot::waitForPeriodData(RobotReading& reading) {
  // The emulator has written this period's IMU samples and pose before answering the sync read,
  // but they come over other links: wait for them. Its last IMU sample of a period is stamped at
  // the period's end (a whole number of periods), the pose too.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.device_timeout_ms);
  const long period_ticks = std::lround(options_.control_period_s * 1e4);
  std::optional<double> period_end;
  bool pose_done = pose_link_ == nullptr;
  while (!(period_end && pose_done)) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw HardwareError(std::string(period_end ? ports_.pose : ports_.imu) +
                          ": no data for this control period within " +
                          std::to_string(options_.device_timeout_ms) + " ms");
    }
    if (!period_end) {
      for (const auto& d : imu_->poll(2)) {
        reading.imu.push_back(imuSampleOf(d));
        const long ticks = long(d.sample_time_fine.value_or(1));
        if (ticks % period_ticks == 0 && ticks * 1e-4 > newest_imu_s_ + 1e-6) {
          period_end = ticks * 1e-4;
        }
      }
    }
    if (!pose_done) {
      Bytes text;
      pose_link_->read(text, period_end ? 2 : 0);
      pose_parser_.feed(std::string(text.begin(), text.end()));
      while (auto p = pose_parser_.next())
        last_pose_ = *p;
      pose_done = period_end && last_pose_ && last_pose_->time_s >= *period_end - 1e-6;
    }
  }
}

RobotReading HardwareRobot::read() {
  RobotReading r;
  std::array<mx::ServoState, ServoBus::kServos> states{};
  bus_->readStates(states, r.servo_error);
  for (std::size_t i = 0; i < states.size(); ++i) {
    r.temperature_c[i] = states[i].temperature_c;
    r.voltage_v[i] = states[i].voltage_v;
    r.power_w += states[i].voltage_v * std::abs(states[i].current_a);
  }
  r.joint_angles = anglesOf(states);
  // Hardware Error Status: of a servo whose replies carry the alert bit, and of all of them
  // every 0.1 s or so, as the robot's own software does.
  ++reads_;
  const bool sweep = reads_ % std::max(1L, long(std::lround(0.1 / options_.control_period_s))) == 0;
  if (sweep) {
    hardware_error_ = bus_->readHardwareErrors();
  } else {
    for (std::uint8_t id = 0; id < ServoBus::kServos; ++id) {
      if ((r.servo_error[id] & dxl::kAlertBit) != 0) {
        hardware_error_[id] = bus_->readHardwareError(id);
      }
    }
  }
  r.hardware_error = hardware_error_;
  if (options_.lockstep && period_pending_) {
    waitForPeriodData(r);
  } else {
    for (const auto& d : imu_->poll(0))
      r.imu.push_back(imuSampleOf(d));
    if (pose_link_) {
      Bytes text;
      pose_link_->read(text, 0);
      pose_parser_.feed(std::string(text.begin(), text.end()));
      while (auto p = pose_parser_.next())
        last_pose_ = *p;
    }
  }
  period_pending_ = false;
  r.tilt = tiltSamplesOf(r.imu);  // the robot knows its tilt from the IMU only
  if (!r.imu.empty())
    newest_imu_s_ = std::max(newest_imu_s_, r.imu.back().time_s);
  if (last_pose_) {
    r.position_m = Eigen::Vector3d(last_pose_->x_m, last_pose_->y_m, last_pose_->z_m);
  }
  r.time_s = newest_imu_s_;
  board_->poll(0);
  if (board_->state()) {
    const auto& s = *board_->state();
    for (std::size_t l = 0; l < 4; ++l) {
      r.leg_length_mm[l] = {s.position_mm[2 * l], s.position_mm[2 * l + 1]};
    }
    for (std::size_t i = 0; i < 8; ++i)
      r.actuator_status[i] = s.status[i];
  }
  if (!board_->stateIsAfterCommand()) {
    r.actuator_status.fill(1);  // not known since the last command: as if still moving
  }
  if (board_->stateAgeS() > 2.0 && board_->state()) {
    throw HardwareError(ports_.board + ": the actuator board has been silent for " +
                        formatFixed(board_->stateAgeS(), 1) + " s");
  }
  return r;
}

void HardwareRobot::rebootServos() {
  for (std::uint8_t id = 0; id < ServoBus::kServos; ++id) {
    bus_->reboot(id);
  }
  if (!options_.lockstep) {
    std::this_thread::sleep_for(std::chrono::seconds(3));  // as the robot's restart sequence
  }
  // The node's restart sequence: reply level, gains, and a low profile velocity so the servos
  // creep back to their goals; the next walk lifts it (commandLegLengths).
  bus_->setStatusReturnLevel(1);
  bus_->writePositionGains();
  bus_->setProfileVelocity(kRestartProfileVelocity);
  profile_velocity_ = kRestartProfileVelocity;
  hardware_error_.fill(0);
}

bool HardwareRobot::reconnect() {
  try {
    for (std::uint8_t id = 0; id < ServoBus::kServos; ++id) {
      bus_->ping(id);
    }
    bus_->setStatusReturnLevel(1);
    period_pending_ = false;
    drainPeriodData();
    return true;
  } catch (const HardwareError&) {
    return false;
  }
}

}  // namespace dyret::hw
