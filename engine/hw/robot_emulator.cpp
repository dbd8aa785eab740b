#include "engine/hw/robot_emulator.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/hw/mx_control_table.h"
#include "engine/hw/pose_stream.h"
#include "engine/model/servo_spec.h"

namespace dyret::hw {

namespace {

/// The model with the leg-length actuators at another speed.
std::unique_ptr<RobotModel> withActuatorSpeed(const RobotModel& model, double mm_per_s) {
  std::vector<Joint> joints = model.joints();
  for (const LegDescription& leg : model.legs()) {
    for (int j : {leg.femur_extension_joint, leg.tibia_extension_joint}) {
      if (j >= 0)
        joints[std::size_t(j)].velocity = mm_per_s / 1000.0;
    }
  }
  return std::make_unique<RobotModel>(model.name(), model.links(), joints, model.rootLink(),
                                      model.legs());
}

/// Each servo's control table: the revision's servo of its joint.
std::vector<const mx::ModelTable*> servoTables() {
  std::vector<const mx::ModelTable*> tables;
  for (int i = 0; i < 12; ++i)
    tables.push_back(servoForJoint(i % 3).name == kMx106.name ? &mx::mx106Table() : &mx::mx64Table());
  return tables;
}

Bytes poseLineBytes(double time_s, const Eigen::Vector3d& p) {
  const std::string line = poseLine({time_s, p.x(), p.y(), p.z(), 0.0});
  return Bytes(line.begin(), line.end());
}

}  // namespace

std::string EmulatorStats::toJson() const {
  std::string faults = "[";
  for (std::size_t i = 0; i < faults_fired.size(); ++i) {
    faults += (i ? ", \"" : "\"") + faults_fired[i] + "\"";
  }
  faults += "]";
  return "{\"evaluations\": " + std::to_string(evaluations) +
         ", \"placements\": " + std::to_string(placements) +
         ", \"goal_writes\": " + std::to_string(goal_writes) +
         ", \"joint_goals_outside_limits\": " + std::to_string(joint_goals_outside_limits) +
         ", \"joint_goals_too_fast\": " + std::to_string(joint_goals_too_fast) +
         ", \"leg_lengths_out_of_range\": " + std::to_string(leg_lengths_out_of_range) +
         ", \"commands_before_homing\": " + std::to_string(commands_before_homing) +
         ", \"corrupt_servo_packets\": " + std::to_string(corrupt_servo_packets) +
         ", \"corrupt_board_frames\": " + std::to_string(corrupt_board_frames) +
         ", \"corrupt_imu_messages\": " + std::to_string(corrupt_imu_messages) +
         ", \"messages_dropped_unread\": " + std::to_string(messages_dropped_unread) +
         ", \"faults_fired\": " + faults + "}";
}

RobotEmulator::RobotEmulator(const RobotModel& model, EmulatorOptions options)
    : model_(withActuatorSpeed(model, options.actuator_speed_mm_per_s)),
      options_(std::move(options)),
      bus_(servoTables()),
      imu_(SimConfig{}.imu_rate_hz),
      fault_fired_(options_.faults.size(), false) {
  robot_ = std::make_unique<SimulatedRobot>(*model_, options_.surface, options_.voltage_v,
                                            options_.noise_seed);
  // The servos' own Torque Enable decides (all off at power-up). Free-running, the limp robot
  // sits on its stand until the operator stands it up (the first torque-on for all).
  robot_->setTorque(true);
  robot_->holdOnStand(options_.free_running);
  servo_pty_ = std::make_unique<PseudoTerminal>("servo bus");
  board_pty_ = std::make_unique<PseudoTerminal>("actuator board");
  imu_pty_ = std::make_unique<PseudoTerminal>("IMU");

  // The limits the emulator checks commands against, read off the model by itself.
  for (std::size_t l = 0; l < 4; ++l) {
    const LegDescription& leg = model_->legs()[l];
    const int joints[3] = {leg.coxa_joint, leg.femur_joint, leg.tibia_joint};
    const double signs[3] = {leg.coxa_axis_sign, leg.femur_axis_sign, leg.tibia_axis_sign};
    for (std::size_t j = 0; j < 3; ++j) {
      const Joint& joint = model_->joints()[std::size_t(joints[j])];
      const double a = signs[j] * joint.lower, b = signs[j] * joint.upper;
      joint_limits_[l][j] = {std::min(a, b), std::max(a, b)};
    }
  }
  for (int j = 0; j < 3; ++j) {
    max_step_rad_[std::size_t(j)] = servoForJoint(j).noLoadRpm(options_.voltage_v) * 2.0 *
                                    std::numbers::pi / 60.0 * robot_->controlPeriodS();
  }
  reading_ = robot_->read();
  measureServos();
  // At power-up a servo's goal is where it stands.
  for (std::size_t i = 0; i < 12; ++i) {
    EmulatedServo& servo = bus_.servo(i);
    Bytes goal;
    putLe32(goal, std::uint32_t(servo.valueAt(mx::kPresentPosition, 4)));
    servo.write(mx::kGoalPosition, goal);
    previous_goal_raw_[i] = servo.goalPosition();
  }
  applyServoSettings();

  pose_listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  const int yes = 1;
  ::setsockopt(pose_listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(std::uint16_t(options_.pose_port));
  if (pose_listen_fd_ < 0 ||
      ::bind(pose_listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(pose_listen_fd_, 4) != 0) {
    throw HardwareError("pose stream: cannot listen on 127.0.0.1:" +
                        std::to_string(options_.pose_port));
  }
  socklen_t size = sizeof address;
  ::getsockname(pose_listen_fd_, reinterpret_cast<sockaddr*>(&address), &size);
  pose_port_ = ntohs(address.sin_port);
}

RobotEmulator::~RobotEmulator() {
  for (int fd : pose_clients_)
    ::close(fd);
  if (pose_listen_fd_ >= 0)
    ::close(pose_listen_fd_);
}

double RobotEmulator::servoTemperature(std::size_t id) const {
  const double simulated = reading_.temperature_c[id];
  return forced_temperature_c_[id] ? std::max(*forced_temperature_c_[id], simulated) : simulated;
}

void RobotEmulator::applyServoSettings() {
  for (std::size_t i = 0; i < 12; ++i) {
    const EmulatedServo& servo = bus_.servo(i);
    ServoSettings settings;
    settings.torque_on = servo.torqueOn();
    settings.p_gain = servo.positionPGain();
    settings.i_gain = servo.positionIGain();
    settings.d_gain = servo.positionDGain();
    settings.profile_velocity_rad_per_s = servo.profileVelocity() * mx::kVelocityUnitRadPerS;
    robot_->setServoSettings(int(i / 3), int(i % 3), settings);
  }
}

void RobotEmulator::measureServos() {
  const PhysicsState& state = robot_->world().state();
  const auto period_ms = std::uint16_t(std::lround(double(period_index_) *
                                                   robot_->controlPeriodS() * 1000.0));
  for (std::size_t i = 0; i < 12; ++i) {
    const JointReading& joint = state.joints[i / 3][i % 3];
    const ServoModel model(servoForJoint(int(i % 3)), reading_.voltage_v[i]);
    ServoMeasurement m;
    m.position = mx::angleToRaw(joint.position_rad);
    m.velocity = std::int32_t(std::lround(joint.velocity_rad_per_s / mx::kVelocityUnitRadPerS));
    // Signed: the current flows the way the servo pushes.
    const double current_a = std::copysign(model.motorCurrentA(joint.torque_nm), joint.torque_nm);
    m.current = std::int16_t(std::clamp(std::lround(current_a / mx::kCurrentUnitA), -2047L, 2047L));
    m.pwm = std::int16_t(std::lround(joint.duty * 885.0));
    m.position_trajectory = mx::angleToRaw(joint.trajectory_rad);
    m.input_voltage = std::uint16_t(std::lround(reading_.voltage_v[i] * 10.0));
    m.temperature = std::uint8_t(std::clamp(std::lround(servoTemperature(i)), 0L, 255L));
    m.moving = std::abs(m.velocity) > bus_.servo(i).valueAt(mx::kMovingThreshold, 4);
    m.realtime_tick_ms = period_ms;
    bus_.servo(i).measure(m);
  }
}

Bytes RobotEmulator::garble(Bytes bytes) {
  if (std::chrono::steady_clock::now() >= noise_until_) {
    return bytes;
  }
  // Junk before the message, and now and then a flipped byte inside it.
  const std::size_t junk = noise_rng_() % 9;
  Bytes out;
  for (std::size_t i = 0; i < junk; ++i)
    out.push_back(std::uint8_t(noise_rng_()));
  if (!bytes.empty() && noise_rng_() % 5 == 0) {
    bytes[noise_rng_() % bytes.size()] ^= std::uint8_t(1 + noise_rng_() % 255);
  }
  out.insert(out.end(), bytes.begin(), bytes.end());
  return out;
}

void RobotEmulator::send(ByteLink& link, const Bytes& bytes) {
  // A device's UART sends whether anyone listens: while the host does not read and the
  // terminal's buffer is full, the bytes are lost, never waited for (the emulator would stall).
  pollfd room{link.fileDescriptor(), POLLOUT, 0};
  if (::poll(&room, 1, 0) <= 0 || !(room.revents & POLLOUT)) {
    ++stats_.messages_dropped_unread;
    return;
  }
  link.write(garble(bytes));
}

std::array<LegAngles, 4> RobotEmulator::goalAngles() const {
  std::array<LegAngles, 4> angles{};
  for (std::size_t l = 0; l < 4; ++l) {
    angles[l] = {mx::rawToAngle(bus_.servo(l * 3).goalPosition()),
                 mx::rawToAngle(bus_.servo(l * 3 + 1).goalPosition()),
                 mx::rawToAngle(bus_.servo(l * 3 + 2).goalPosition())};
  }
  return angles;
}

void RobotEmulator::place() {
  robot_->place(goalAngles());
  robot_->setTorque(true);
  reading_ = robot_->read();
  periods_since_placement_ = 0;
  placed_at_goal_ = true;
  for (std::size_t i = 0; i < 8; ++i) {
    const LegExtension& e = reading_.leg_length_mm[i / 2];
    placed_at_goal_ = placed_at_goal_ &&
                      std::abs((i % 2 == 0 ? e.femur_mm : e.tibia_mm) - leg_goal_mm_[i]) <= 2.0;
  }
  ++stats_.placements;
  if (on_change_)
    on_change_();
}

void RobotEmulator::checkGoals() {
  bool changed = false;
  for (std::size_t i = 0; i < 12; ++i) {
    const std::int32_t raw = bus_.servo(i).goalPosition();
    if (raw == previous_goal_raw_[i])
      continue;
    changed = true;
    const double goal = mx::rawToAngle(raw);
    const double previous = mx::rawToAngle(previous_goal_raw_[i]);
    const auto [lo, hi] = joint_limits_[i / 3][i % 3];
    constexpr double kCount = 2.0 * std::numbers::pi / 4096.0;
    if (goal < lo - kCount || goal > hi + kCount)
      ++stats_.joint_goals_outside_limits;
    if (bus_.servo(i).torqueOn() &&
        std::abs(goal - previous) > max_step_rad_[i % 3] + 2 * kCount) {
      ++stats_.joint_goals_too_fast;
    }
    previous_goal_raw_[i] = raw;
  }
  stats_.goal_writes += changed ? 1 : 0;  // periods that brought new goals
}

void RobotEmulator::advancePeriod() {
  checkFaults();
  checkGoals();
  applyServoSettings();
  robot_->commandJoints(goalAngles());
  reading_ = robot_->read();
  ++periods_since_placement_;
  // The period's IMU samples and pose go out before the host's sync read is answered. They are
  // stamped on the emulator's period clock: the k samples of period n at (n - 1 + i / k) periods,
  // the last one and the pose exactly at the period's end, so a lockstep host knows when it has
  // the whole period.
  ++period_index_;
  measureServos();
  const double period = robot_->controlPeriodS();
  const std::size_t k = reading_.imu.size();
  for (std::size_t i = 0; i < k; ++i) {
    ImuSample s = reading_.imu[i];
    s.time_s = (double(period_index_ - 1) + double(i + 1) / double(k)) * period;
    const Bytes message = imu_.sample(s);
    if (message.empty())
      continue;
    try {
      send(imu_pty_->link(), message);
    } catch (const HardwareError&) {
    }
  }
  if (reading_.position_m) {
    const Eigen::Vector3d& p = *reading_.position_m;
    const Bytes garbled = garble(poseLineBytes(double(period_index_) * period, p));
    const std::string line(garbled.begin(), garbled.end());
    for (std::size_t i = 0; i < pose_clients_.size();) {
      if (::send(pose_clients_[i], line.data(), line.size(), MSG_NOSIGNAL | MSG_DONTWAIT) < 0 &&
          errno != EAGAIN) {
        ::close(pose_clients_[i]);
        pose_clients_.erase(pose_clients_.begin() + long(i));
      } else {
        ++i;
      }
    }
  }
}

void RobotEmulator::checkFaults() {
  for (std::size_t i = 0; i < options_.faults.size(); ++i) {
    const EmulatorFault& f = options_.faults[i];
    if (f.at_evaluation != stats_.evaluations)
      continue;
    if (f.kind == EmulatorFault::Kind::kFall) {
      // A shove from the side once the robot walks (or 10 s after it stood up at the start line
      // with its legs at their lengths), for 0.5 s.
      const bool walking = reading_.position_m &&
                           std::hypot(reading_.position_m->x(), reading_.position_m->y()) > 0.1;
      if (!fault_fired_[i] && placed_at_goal_ && (walking || periods_since_placement_ > 500)) {
        fire(f);
        fault_fired_[i] = true;
        periods_since_placement_ = 0;
        robot_->push(Eigen::Vector3d(250.0, 0.0, 0.0));
      } else if (fault_fired_[i] && periods_since_placement_ == 25) {
        robot_->push(Eigen::Vector3d::Zero());
      }
      continue;
    }
    if (fault_fired_[i] || f.kind == EmulatorFault::Kind::kStuckActuator)
      continue;
    // The others strike 1 s after the robot stood up.
    if (periods_since_placement_ < 50)
      continue;
    fault_fired_[i] = true;
    fire(f);
  }
}

void RobotEmulator::fire(const EmulatorFault& f) {
  stats_.faults_fired.push_back(faultKindName(f.kind) + " at evaluation " +
                                std::to_string(stats_.evaluations));
  switch (f.kind) {
    case EmulatorFault::Kind::kOverheat:
      forced_temperature_c_[std::size_t(f.servo)] = f.temperature_c;
      break;
    case EmulatorFault::Kind::kLinkDrop:
      link_down_until_ =
          std::chrono::steady_clock::now() + std::chrono::milliseconds(long(f.seconds * 1000));
      break;
    case EmulatorFault::Kind::kHardwareError:
      // That servo's firmware: an armed error (overload is, by default) shuts it down alone.
      bus_.servo(std::size_t(f.servo)).raiseHardwareError(f.bits);
      applyServoSettings();
      break;
    case EmulatorFault::Kind::kStuckActuator:
      stuck_actuator_ = f.actuator;
      break;
    case EmulatorFault::Kind::kNoise:
      noise_until_ =
          std::chrono::steady_clock::now() + std::chrono::milliseconds(long(f.seconds * 1000));
      break;
    case EmulatorFault::Kind::kFall:
      break;
  }
  if (on_change_)
    on_change_();
}

void RobotEmulator::handleServoPacket(const dxl::Packet& p) {
  if (p.instruction == dxl::kSyncRead) {
    // Resting limp, an overheated servo cools (2 C per reading: fast, for rehearsals).
    for (std::size_t i = 0; i < 12; ++i) {
      std::optional<double>& forced = forced_temperature_c_[i];
      if (forced && !bus_.servo(i).torqueOn()) {
        *forced -= 2.0;
        if (*forced <= reading_.temperature_c[i])
          forced.reset();
      }
    }
    measureServos();
  }
  const EmulatedServoBus::Outcome outcome = bus_.handle(p);
  if (!outcome.replies.empty()) {
    try {
      send(servo_pty_->link(), outcome.replies);
    } catch (const HardwareError&) {
      // No host reading: the replies are lost, as on a real bus.
    }
  }
  if (outcome.settings_changed)
    applyServoSettings();
  if (outcome.torque_on_for_all)
    place();  // torque on for all: the operator has stood the robot at the start line
  if (outcome.goal_position_written && !options_.free_running)
    advancePeriod();  // lockstep: the host's goal write is the clock
}

void RobotEmulator::serveServoBus() {
  Bytes incoming;
  servo_pty_->link().read(incoming, 0);
  if (std::chrono::steady_clock::now() < link_down_until_) {
    return;  // the cable is out: bytes go nowhere
  }
  servo_parser_.feed(incoming);
  while (auto p = servo_parser_.next()) {
    handleServoPacket(*p);
  }
  stats_.corrupt_servo_packets = long(servo_parser_.crcErrors());
}

void RobotEmulator::publishBoardState() {
  rosserial::BoardState s;
  for (std::size_t i = 0; i < 8; ++i) {
    const LegExtension& e = reading_.leg_length_mm[i / 2];
    const double position = i % 2 == 0 ? e.femur_mm : e.tibia_mm;
    s.position_mm[i] = float(position);
    const bool running = std::abs(position - leg_goal_mm_[i]) > 0.25;
    s.status[i] = stuck_actuator_ && *stuck_actuator_ == int(i) ? rosserial::kStuck
                  : running                                     ? rosserial::kRunning
                                                                : rosserial::kResting;
    s.pwm[i] = running ? 255 : 0;
    s.raw[i] = std::uint16_t(std::lround(position / (16.0 / 7.0) * 1024.0)) % 1024;
  }
  send(board_pty_->link(), rosserial::encodeFrame(rosserial::kStateTopic, encodeBoardState(s)));
}

void RobotEmulator::serveBoard() {
  using namespace rosserial;
  Bytes incoming;
  board_pty_->link().read(incoming, 0);
  board_parser_.feed(incoming);
  while (auto f = board_parser_.next()) {
    if (f->topic == kPublisher) {
      // The topic request: a time request, then the publishers, then the subscribers.
      send(board_pty_->link(), encodeFrame(kTime, encodeTime(0, 0)));
      send(board_pty_->link(),
           encodeFrame(kPublisher, encodeTopicInfo({kStateTopic, kStateTopicName, kStateType,
                                                    kStateMd5, 512})));
      send(board_pty_->link(),
           encodeFrame(kSubscriber, encodeTopicInfo({kCommandTopic, kCommandTopicName, kCommandType,
                                                     kCommandMd5, 512})));
      board_configured_ = true;
    } else if (f->topic == kTxStop) {
      board_configured_ = false;
    } else if (f->topic == kCommandTopic && board_configured_) {
      const auto values = decodeCommand(f->data);
      if (!values || !(values->size() == 1 || values->size() == 2 || values->size() == 8)) {
        continue;
      }
      const bool home_command = values->size() == 1 && (*values)[0] < 0.0F;
      if (!homed_ && !home_command) {
        ++stats_.commands_before_homing;  // the board ignores them, as the real one does
        continue;
      }
      if (home_command) {
        homed_ = true;  // the legs start retracted: the limit switches trip at once
      } else {
        ++stats_.evaluations;
      }
      std::array<float, 8> goal{};
      for (std::size_t i = 0; i < 8; ++i) {
        const float v = values->size() == 1   ? (*values)[0]
                        : values->size() == 2 ? (*values)[i % 2]
                                              : (*values)[i];
        const float limit = i % 2 == 0 ? 50.0F : 95.0F;
        if (!(v >= 0.0F && v <= limit) && !(values->size() == 1 && v < 0.0F)) {
          ++stats_.leg_lengths_out_of_range;
        }
        goal[i] = std::clamp(v, 0.0F, limit);  // a negative single value homes: to 0
      }
      stuck_actuator_.reset();
      for (std::size_t i = 0; i < options_.faults.size(); ++i) {
        const EmulatorFault& fault = options_.faults[i];
        if (fault.kind == EmulatorFault::Kind::kStuckActuator && !fault_fired_[i] &&
            fault.at_evaluation == stats_.evaluations) {
          fault_fired_[i] = true;
          fire(fault);
        }
      }
      if (stuck_actuator_) {
        // The stuck motor stays where it is.
        const LegExtension& e = reading_.leg_length_mm[std::size_t(*stuck_actuator_) / 2];
        goal[std::size_t(*stuck_actuator_)] =
            std::clamp(float(*stuck_actuator_ % 2 == 0 ? e.femur_mm : e.tibia_mm), 0.0F,
                       *stuck_actuator_ % 2 == 0 ? 50.0F : 95.0F);
      }
      leg_goal_mm_ = goal;
      placed_at_goal_ = false;  // the robot is set at the start line after the legs get there
      std::array<LegExtension, 4> legs{};
      for (std::size_t l = 0; l < 4; ++l)
        legs[l] = {goal[2 * l], goal[2 * l + 1]};
      robot_->commandLegLengths(Morphology::perLeg(legs, MorphologyLimits::fromModel(*model_)));
      if (on_change_)
        on_change_();
    }
  }
  stats_.corrupt_board_frames = long(board_parser_.checksumErrors());
  const auto now = std::chrono::steady_clock::now();
  if (board_configured_ && now >= next_board_state_) {
    publishBoardState();
    next_board_state_ = now + std::chrono::milliseconds(100);
  }
  if (board_configured_ && now >= next_time_request_) {
    send(board_pty_->link(), rosserial::encodeFrame(rosserial::kTime, rosserial::encodeTime(0, 0)));
    next_time_request_ = now + std::chrono::milliseconds(2500);
  }
}

void RobotEmulator::serveImu() {
  Bytes incoming;
  imu_pty_->link().read(incoming, 0);
  imu_parser_.feed(incoming);
  while (auto m = imu_parser_.next()) {
    const Bytes answer = imu_.handle(*m);
    if (!answer.empty())
      send(imu_pty_->link(), answer);
  }
  stats_.corrupt_imu_messages = long(imu_parser_.checksumErrors());
}

void RobotEmulator::servePose() {
  const int fd = ::accept4(pose_listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd >= 0)
    pose_clients_.push_back(fd);
}

void RobotEmulator::run(const std::atomic<bool>& stop, const std::function<void()>& on_change) {
  using Clock = std::chrono::steady_clock;
  on_change_ = on_change;
  const auto period = std::chrono::microseconds(std::lround(robot_->controlPeriodS() * 1e6));
  next_period_ = Clock::now() + period;
  while (!stop) {
    int wait_ms = 20;
    if (options_.free_running) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(next_period_ - Clock::now());
      wait_ms = int(std::clamp<long>(left.count(), 0, 20));
    }
    pollfd fds[4] = {{servo_pty_->link().fileDescriptor(), POLLIN, 0},
                     {board_pty_->link().fileDescriptor(), POLLIN, 0},
                     {imu_pty_->link().fileDescriptor(), POLLIN, 0},
                     {pose_listen_fd_, POLLIN, 0}};
    ::poll(fds, 4, wait_ms);
    try {
      if (fds[0].revents & POLLIN)
        serveServoBus();
      serveBoard();
      if (fds[2].revents & POLLIN)
        serveImu();
      if (fds[3].revents & POLLIN)
        servePose();
      // Free-running: the robot moves, the IMU and the pose stream send, on the wall clock,
      // whether or not the host talks. A late period is caught up, never skipped, but one at a
      // time with the bus served in between, so a reply never waits for more than one period.
      if (options_.free_running && Clock::now() >= next_period_) {
        advancePeriod();
        next_period_ += period;
      }
    } catch (const Error&) {
      // A host that stopped reading (its replies are dropped) or a command the robot cannot
      // follow: the emulated robot carries on, as the real one would.
    }
  }
  // What the host wrote before the stop is in the terminal already: take it, so the servos'
  // tables hold every write that was sent.
  try {
    serveServoBus();
  } catch (const Error&) {
  }
}

}  // namespace dyret::hw
