#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "engine/hw/actuator_board.h"
#include "engine/hw/byte_link.h"
#include "engine/hw/imu_client.h"
#include "engine/hw/pose_stream.h"
#include "engine/eval/robot_backend.h"
#include "engine/hw/servo_bus.h"
#include "engine/model/robot_model.h"

namespace dyret::hw {

/// Where the physical robot's devices are.
struct HardwarePorts {
  std::string servo;  ///< Dynamixel bus, 1 Mbaud (or tcp://HOST:PORT)
  std::string board;  ///< actuator board, rosserial at 57600
  std::string imu;    ///< Xsens MTi, 115200
  std::string pose;   ///< tcp://HOST:PORT of a pose line stream; empty: the operator measures
  int servo_baud{1000000};
  int board_baud{57600};
  int imu_baud{115200};
};

struct HardwareOptions {
  /// Lockstep with an emulated robot: its clock advances one control period per goal write, and
  /// each period waits for that period's IMU sample and pose. Off: real time, as on the robot.
  bool lockstep{false};
  double control_period_s{0.02};
  int device_timeout_ms{300};
};

/// The physical DyRET (or its emulator) over its serial links: 12 servos on the Dynamixel bus,
/// the leg-length actuator board, the IMU and an optional pose stream.
class HardwareRobot : public RobotBackend {
 public:
  /// Opens and configures every device. @throws HardwareError naming the port and the reason
  HardwareRobot(const RobotModel& model, HardwarePorts ports, HardwareOptions options);
  ~HardwareRobot() override;

  std::string name() const override { return "hardware"; }
  double controlPeriodS() const override { return options_.control_period_s; }
  void setTorque(bool on) override;
  void commandLegLengths(const Morphology& morphology) override;
  void commandJoints(const std::array<LegAngles, 4>& goals) override;
  RobotReading read() override;
  void rebootServos() override;
  bool reconnect() override;
  bool realTime() const override { return !options_.lockstep; }

 private:
  void openAll();
  void homeLegs();
  void drainPeriodData();
  void waitForPeriodData(RobotReading& reading);

  const RobotModel& model_;
  HardwarePorts ports_;
  HardwareOptions options_;
  std::unique_ptr<ByteLink> servo_link_, board_link_, imu_link_, pose_link_;
  std::unique_ptr<ServoBus> bus_;
  std::unique_ptr<ActuatorBoard> board_;
  std::unique_ptr<ImuClient> imu_;
  PoseLineParser pose_parser_;
  std::optional<PoseSample> last_pose_;
  double newest_imu_s_{-1.0};
  bool period_pending_{false};
  long reads_{0};
  std::array<std::uint8_t, 12> hardware_error_{};
  std::uint32_t profile_velocity_{0};  ///< what the servos were last told (0 at power-up)
  std::chrono::steady_clock::time_point next_period_{};
};

}  // namespace dyret::hw
