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

double jointValue(const LegAngles& a, int j) {
  return j == 0 ? a.coxa_rad : j == 1 ? a.femur_rad : a.tibia_rad;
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
         ", \"faults_fired\": " + faults + "}";
}

RobotEmulator::RobotEmulator(const RobotModel& model, EmulatorOptions options)
    : model_(withActuatorSpeed(model, options.actuator_speed_mm_per_s)),
      options_(std::move(options)),
      fault_fired_(options_.faults.size(), false) {
  robot_ = std::make_unique<SimulatedRobot>(*model_, options_.surface, options_.voltage_v,
                                            options_.noise_seed);
  robot_->setTorque(false);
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
  for (std::size_t l = 0; l < 4; ++l) {
    servos_[l * 3 + 0].goal_raw = mx::angleToRaw(reading_.joint_angles[l].coxa_rad);
    servos_[l * 3 + 1].goal_raw = mx::angleToRaw(reading_.joint_angles[l].femur_rad);
    servos_[l * 3 + 2].goal_raw = mx::angleToRaw(reading_.joint_angles[l].tibia_rad);
  }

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
  return servos_[id].forced_temperature_c ? std::max(*servos_[id].forced_temperature_c, simulated)
                                          : simulated;
}

Bytes RobotEmulator::controlTable(std::uint8_t id) const {
  Bytes table(147, 0);
  const std::uint16_t model =
      servoForJoint(id % 3).name == kMx106.name ? mx::kModelMx106 : mx::kModelMx64;
  table[0] = std::uint8_t(model & 0xFF);
  table[1] = std::uint8_t(model >> 8);
  table[mx::kTemperatureLimit] = 80;
  table[mx::kTorqueEnable] = servos_[id].torque ? 1 : 0;
  table[mx::kStatusReturnLevel] = servos_[id].return_level;
  table[mx::kHardwareErrorStatus] = servos_[id].hardware_error;
  const LegAngles& a = reading_.joint_angles[id / 3];
  mx::ServoState s;
  s.voltage_v = reading_.voltage_v[id];
  s.temperature_c = servoTemperature(id);
  s.current_a = reading_.power_w / 12.0 / std::max(1.0, s.voltage_v);
  const Bytes block =
      mx::encodeStateBlock(s, mx::angleToRaw(jointValue(a, int(id % 3))), servos_[id].goal_raw);
  std::copy(block.begin(), block.end(), table.begin() + mx::kStateBlockAddress);
  Bytes goal;
  putLe32(goal, std::uint32_t(servos_[id].goal_raw));
  std::copy(goal.begin(), goal.end(), table.begin() + mx::kGoalPosition);
  return table;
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
  link.write(garble(bytes));
}

void RobotEmulator::reply(std::uint8_t id, const Bytes& parameters) {
  const std::uint8_t error = servos_[id].hardware_error != 0 ? dxl::kAlertBit : 0;
  try {
    send(servo_pty_->link(), dxl::encodeStatus(id, error, parameters));
  } catch (const HardwareError&) {
    // No host reading: the reply is lost, as on a real bus.
  }
}

std::array<LegAngles, 4> RobotEmulator::goalAngles() const {
  std::array<LegAngles, 4> angles{};
  for (std::size_t l = 0; l < 4; ++l) {
    angles[l] = {mx::rawToAngle(servos_[l * 3].goal_raw),
                 mx::rawToAngle(servos_[l * 3 + 1].goal_raw),
                 mx::rawToAngle(servos_[l * 3 + 2].goal_raw)};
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

void RobotEmulator::applyGoals(const std::vector<std::int32_t>& raw) {
  ++stats_.goal_writes;
  for (std::size_t i = 0; i < raw.size() && i < 12; ++i) {
    const double goal = mx::rawToAngle(raw[i]);
    const double previous = mx::rawToAngle(servos_[i].goal_raw);
    const auto [lo, hi] = joint_limits_[i / 3][i % 3];
    constexpr double kCount = 2.0 * std::numbers::pi / 4096.0;
    if (goal < lo - kCount || goal > hi + kCount)
      ++stats_.joint_goals_outside_limits;
    if (servos_[i].torque && std::abs(goal - previous) > max_step_rad_[i % 3] + 2 * kCount) {
      ++stats_.joint_goals_too_fast;
    }
    servos_[i].goal_raw = raw[i];
  }
  advancePeriod();
}

void RobotEmulator::advancePeriod() {
  checkFaults();
  robot_->commandJoints(goalAngles());
  reading_ = robot_->read();
  ++periods_since_placement_;
  // The period's IMU samples and pose go out before the host's sync read is answered. They are
  // stamped on the emulator's period clock: the k samples of period n at (n - 1 + i / k) periods,
  // the last one and the pose exactly at the period's end, so a lockstep host knows when it has
  // the whole period.
  ++period_index_;
  const double period = robot_->controlPeriodS();
  if (imu_measuring_) {
    const std::size_t k = reading_.imu.size();
    for (std::size_t i = 0; i < k; ++i) {
      const ImuSample& s = reading_.imu[i];
      const double deg = 180.0 / std::numbers::pi;
      const double euler[3] = {s.attitude.roll_rad * deg, s.attitude.pitch_rad * deg,
                               s.attitude.yaw_rad * deg};
      const double acc[3] = {s.linear_acceleration_m_per_s2.x(), s.linear_acceleration_m_per_s2.y(),
                             s.linear_acceleration_m_per_s2.z()};
      const double gyro[3] = {s.angular_velocity_rad_per_s.x(), s.angular_velocity_rad_per_s.y(),
                              s.angular_velocity_rad_per_s.z()};
      const double time_s = (double(period_index_ - 1) + double(i + 1) / double(k)) * period;
      const auto ticks = std::uint32_t(std::lround(time_s * 1e4));
      try {
        send(imu_pty_->link(),
             xsens::encodeMessage(xsens::kMtData2,
                                  xsens::encodeMtData2(imu_counter_++, ticks, euler, acc, gyro)));
      } catch (const HardwareError&) {
      }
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
      servos_[std::size_t(f.servo)].forced_temperature_c = f.temperature_c;
      break;
    case EmulatorFault::Kind::kLinkDrop:
      link_down_until_ =
          std::chrono::steady_clock::now() + std::chrono::milliseconds(long(f.seconds * 1000));
      break;
    case EmulatorFault::Kind::kHardwareError:
      servos_[std::size_t(f.servo)].hardware_error = f.bits;
      // Shutdown: the servo drops its torque; the emulated robot goes limp.
      for (Servo& s : servos_)
        s.torque = false;
      robot_->setTorque(false);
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
  const auto replies = [&](std::uint8_t id) { return servos_[id].return_level >= 2; };
  const bool broadcast = p.id == dxl::kBroadcastId;
  if (!broadcast && p.id >= 12)
    return;  // nobody with that ID on this bus
  switch (p.instruction) {
    case dxl::kPing:
      for (std::uint8_t id = 0; id < 12; ++id) {
        if (broadcast || id == p.id) {
          const Bytes table = controlTable(id);
          reply(id, {table[0], table[1], 44});
        }
      }
      return;
    case dxl::kRead: {
      if (broadcast || p.parameters.size() != 4)
        return;
      const std::uint16_t address = le16(&p.parameters[0]);
      const std::uint16_t length = le16(&p.parameters[2]);
      const Bytes table = controlTable(p.id);
      if (std::size_t(address) + length > table.size() || length == 0) {
        send(servo_pty_->link(), dxl::encodeStatus(p.id, 7, {}));  // access error
        return;
      }
      reply(p.id, Bytes(table.begin() + address, table.begin() + address + length));
      return;
    }
    case dxl::kWrite: {
      if (p.parameters.size() < 3)
        return;
      const std::uint16_t address = le16(&p.parameters[0]);
      const Bytes data(p.parameters.begin() + 2, p.parameters.end());
      for (std::uint8_t id = 0; id < 12; ++id) {
        if (!(broadcast || id == p.id))
          continue;
        Servo& s = servos_[id];
        if (address == mx::kTorqueEnable && data.size() == 1) {
          const bool on = data[0] != 0 && s.hardware_error == 0;
          s.torque = on;
          if (!on) {
            robot_->setTorque(false);
          } else if (id == 11) {
            place();  // torque on for all: the robot stands at the start line
          }
        } else if (address == mx::kStatusReturnLevel && data.size() == 1) {
          s.return_level = std::min<std::uint8_t>(data[0], 2);
        } else if (address == mx::kGoalPosition && data.size() == 4) {
          s.goal_raw = std::int32_t(le32(data.data()));
        }
        if (!broadcast && replies(id))
          reply(id, {});
      }
      return;
    }
    case dxl::kReboot:
      for (std::uint8_t id = 0; id < 12; ++id) {
        if (broadcast || id == p.id) {
          servos_[id] = Servo{false, 2, servos_[id].goal_raw, 0, std::nullopt};
        }
      }
      robot_->setTorque(false);
      return;
    case dxl::kSyncWrite: {
      if (!broadcast || p.parameters.size() < 4)
        return;
      const std::uint16_t address = le16(&p.parameters[0]);
      const std::uint16_t length = le16(&p.parameters[2]);
      if (address != mx::kGoalPosition || length != 4)
        return;
      std::vector<std::int32_t> raw;
      for (std::size_t o = 4; o + 5 <= p.parameters.size(); o += 5) {
        if (p.parameters[o] == raw.size())
          raw.push_back(std::int32_t(le32(&p.parameters[o + 1])));
      }
      if (raw.size() == 12)
        applyGoals(raw);
      return;
    }
    case dxl::kSyncRead: {
      if (!broadcast || p.parameters.size() < 4)
        return;
      const std::uint16_t address = le16(&p.parameters[0]);
      const std::uint16_t length = le16(&p.parameters[2]);
      for (std::size_t o = 4; o < p.parameters.size(); ++o) {
        const std::uint8_t id = p.parameters[o];
        if (id >= 12)
          continue;
        Servo& s = servos_[id];
        if (s.forced_temperature_c && !s.torque) {
          // Resting limp, an overheated servo cools (2 C per reading: fast, for rehearsals).
          *s.forced_temperature_c -= 2.0;
          if (*s.forced_temperature_c <= reading_.temperature_c[id])
            s.forced_temperature_c.reset();
        }
        const Bytes table = controlTable(id);
        if (std::size_t(address) + length <= table.size()) {
          reply(id, Bytes(table.begin() + address, table.begin() + address + length));
        }
      }
      return;
    }
    default:
      if (!broadcast)
        send(servo_pty_->link(), dxl::encodeStatus(p.id, 2, {}));
  }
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
  using namespace xsens;
  Bytes incoming;
  imu_pty_->link().read(incoming, 0);
  imu_parser_.feed(incoming);
  while (auto m = imu_parser_.next()) {
    switch (m->mid) {
      case kGoToConfig:
        imu_measuring_ = false;
        send(imu_pty_->link(), encodeMessage(kGoToConfigAck, {}));
        break;
      case kGoToMeasurement:
        imu_measuring_ = true;
        send(imu_pty_->link(), encodeMessage(kGoToMeasurementAck, {}));
        break;
      case kSetOutputConfiguration:
        send(imu_pty_->link(), encodeMessage(kSetOutputConfigurationAck, m->data));
        break;
      case kReqDeviceId:
        send(imu_pty_->link(), encodeMessage(0x01, {0x03, 0x70, 0x00, 0x01}));
        break;
      case kWakeUpAck:
        break;
      default:
        send(imu_pty_->link(), encodeMessage(kError, {0x04}));  // invalid message
    }
  }
  stats_.corrupt_imu_messages = long(imu_parser_.checksumErrors());
}

void RobotEmulator::servePose() {
  const int fd = ::accept4(pose_listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd >= 0)
    pose_clients_.push_back(fd);
}

void RobotEmulator::run(const std::atomic<bool>& stop, const std::function<void()>& on_change) {
  on_change_ = on_change;
  while (!stop) {
    pollfd fds[4] = {{servo_pty_->link().fileDescriptor(), POLLIN, 0},
                     {board_pty_->link().fileDescriptor(), POLLIN, 0},
                     {imu_pty_->link().fileDescriptor(), POLLIN, 0},
                     {pose_listen_fd_, POLLIN, 0}};
    ::poll(fds, 4, 20);
    try {
      if (fds[0].revents & POLLIN)
        serveServoBus();
      serveBoard();
      if (fds[2].revents & POLLIN)
        serveImu();
      if (fds[3].revents & POLLIN)
        servePose();
    } catch (const Error&) {
      // A host that stopped reading (its replies are dropped) or a command the robot cannot
      // follow: the emulated robot carries on, as the real one would.
    }
  }
}

}  // namespace dyret::hw
