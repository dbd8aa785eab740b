#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/hw/dynamixel_protocol.h"
#include "engine/hw/emulated_imu.h"
#include "engine/hw/emulated_servo_bus.h"
#include "engine/hw/emulator_faults.h"
#include "engine/hw/pseudo_terminal.h"
#include "engine/hw/rosserial_protocol.h"
#include "engine/hw/simulated_robot.h"
#include "engine/hw/xsens_protocol.h"
#include "engine/model/robot_model.h"
#include "engine/model/supply_voltage.h"

namespace dyret::hw {

struct EmulatorOptions {
  Surface surface;
  double voltage_v{kNominalSupplyV};
  /// Leg-length actuator speed (mm/s): the robot's is about 1; faster rehearsals may raise it.
  double actuator_speed_mm_per_s{1.0};
  std::vector<EmulatorFault> faults;
  int pose_port{0};  ///< TCP port of the pose stream on 127.0.0.1 (0: any free one)
  std::uint64_t noise_seed{1};
  /// Free-running: the robot moves on the wall clock, each servo after its own goal, and the IMU
  /// streams by itself. Otherwise lockstep: a Goal Position write advances one control period.
  bool free_running{false};
};

/// What the emulator saw: the commands it checked and what it did.
struct EmulatorStats {
  long evaluations{0};  ///< leg-length commands (every attempt starts with one)
  long placements{0};   ///< torque switched on: the robot stood up at the start line
  long goal_writes{0};
  long joint_goals_outside_limits{0};
  long joint_goals_too_fast{0};
  long leg_lengths_out_of_range{0};
  long commands_before_homing{0};
  long corrupt_servo_packets{0};
  long corrupt_board_frames{0};
  long corrupt_imu_messages{0};
  long messages_dropped_unread{0};  ///< messages lost because the host did not read its link
  std::vector<std::string> faults_fired;
  std::string toJson() const;
};

/// An emulated DyRET for rehearsing hardware runs: the Bullet robot behind the same byte
/// protocols as the real one, on pseudo-terminals (servo bus, actuator board, IMU) and a TCP pose
/// stream. The servos keep their own control tables (gains, profile, torque, errors) and the
/// simulated robot follows them servo by servo. Lockstep (the default): each Goal Position write
/// advances the robot by one control period, so a run against it is deterministic; free-running:
/// the robot moves on the wall clock. Every command is checked against the joint limits, the
/// servo speed limit and the leg-length range, and counted.
class RobotEmulator {
 public:
  RobotEmulator(const RobotModel& model, EmulatorOptions options);
  ~RobotEmulator();

  const std::string& servoPort() const { return servo_pty_->devicePath(); }
  const std::string& boardPort() const { return board_pty_->devicePath(); }
  const std::string& imuPort() const { return imu_pty_->devicePath(); }
  int posePort() const { return pose_port_; }

  /// Serves the devices until `stop` is set. `on_change` is called after each placement and
  /// each fault (to save the stats).
  void run(const std::atomic<bool>& stop, const std::function<void()>& on_change = {});
  const EmulatorStats& stats() const { return stats_; }
  /// The servos' control tables (read them when run() has returned).
  const EmulatedServoBus& servos() const { return bus_; }

 private:
  void serveServoBus();
  void handleServoPacket(const dxl::Packet& packet);
  /// Every byte the emulator sends goes through here: garbled while a noise fault lasts.
  Bytes garble(Bytes bytes);
  void send(ByteLink& link, const Bytes& bytes);
  /// The servos' torque, gains and profile velocity, as their tables hold them, into the robot.
  void applyServoSettings();
  /// The robot's measurements into the servos' tables.
  void measureServos();
  /// Checks the goals against the limits and the servo speed (counted in the stats).
  void checkGoals();
  void place();
  /// The servos' goal positions as joint angles (controller convention).
  std::array<LegAngles, 4> goalAngles() const;
  void advancePeriod();
  void serveBoard();
  void publishBoardState();
  void serveImu();
  void servePose();
  void fire(const EmulatorFault& fault);
  void checkFaults();
  double servoTemperature(std::size_t id) const;

  std::unique_ptr<RobotModel> model_;  ///< with the chosen actuator speed
  EmulatorOptions options_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<PseudoTerminal> servo_pty_, board_pty_, imu_pty_;
  int pose_listen_fd_{-1};
  int pose_port_{0};
  std::vector<int> pose_clients_;
  dxl::PacketParser servo_parser_;
  rosserial::FrameParser board_parser_;
  xsens::MessageParser imu_parser_;
  EmulatedServoBus bus_;
  std::array<std::optional<double>, 12> forced_temperature_c_{};  ///< an overheat fault
  std::array<std::int32_t, 12> previous_goal_raw_{};
  EmulatedImu imu_;
  std::array<std::array<std::pair<double, double>, 3>, 4> joint_limits_{};
  std::array<double, 3> max_step_rad_{};
  RobotReading reading_;
  long period_index_{0};  ///< control periods since the start: the emulator's clock
  std::chrono::steady_clock::time_point next_period_{};  ///< free-running
  bool board_configured_{false};
  bool homed_{false};
  std::array<float, 8> leg_goal_mm_{};
  std::optional<int> stuck_actuator_;
  long periods_since_placement_{0};
  bool placed_at_goal_{false};  ///< the last placement had the legs at their commanded lengths
  std::vector<bool> fault_fired_;
  std::chrono::steady_clock::time_point link_down_until_{};
  std::chrono::steady_clock::time_point noise_until_{};
  std::mt19937_64 noise_rng_{12345};
  std::chrono::steady_clock::time_point next_board_state_{}, next_time_request_{};
  EmulatorStats stats_;
  std::function<void()> on_change_;
};

}  // namespace dyret::hw
