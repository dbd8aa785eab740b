#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/eval/terrain_reading.h"
#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/sim/imu_model.h"
#include "engine/sim/sensor_suite.h"

namespace dyret {

/// How upright the body was at one instant: the fall rule reads these.
struct TiltSample {
  double time_s{0.0};
  double tilt_rad{0.0};         ///< NaN when the simulation's state is no longer finite
  bool body_on_ground{false};   ///< only a simulation knows this
};

/// Everything a protocol runner and the supervisor read from the robot after a control period.
struct RobotReading {
  double time_s{0.0};                       ///< the robot's clock
  std::array<LegAngles, 4> joint_angles{};  ///< measured, controller convention
  std::array<double, 12> temperature_c{};   ///< servos in leg order (coxa, femur, tibia)
  std::array<double, 12> voltage_v{};
  double power_w{0.0};                            ///< electrical power of the 12 servos
  /// An energy meter (J since the backend started), where the backend has one: the simulation
  /// integrates every physics step. Otherwise power_w x period is summed.
  std::optional<double> energy_meter_j;
  std::array<std::uint8_t, 12> servo_error{};     ///< ERR byte of the last reply (0x80: alert)
  std::array<std::uint8_t, 12> hardware_error{};  ///< Hardware Error Status bits (when read)
  std::array<LegExtension, 4> leg_length_mm{};    ///< measured femur/tibia extensions
  std::array<std::uint8_t, 8> actuator_status{};  ///< 0 resting, 1 running, 2 stuck
  std::vector<ImuSample> imu;                     ///< the period's IMU samples (about 100 Hz)
  std::vector<TiltSample> tilt;                   ///< the period's tilt, from the best source
  std::vector<MocapSample> mocap;                 ///< the period's motion-capture samples
  std::optional<Eigen::Vector3d> position_m;      ///< the latest pose (x, y, z), if one came
  std::vector<TerrainReading> terrain;            ///< terrain features published in the period
};

/// A robot a protocol runner drives one control period at a time: the physical DyRET over its
/// serial links, or the simulated one. The evaluation protocol, the evolution and the GUI work
/// the same with either.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual std::string name() const = 0;
  /// Length of one control period (s): a commandJoints() call takes this long on the robot.
  virtual double controlPeriodS() const = 0;
  /// Servo torque on or off (limp) for all 12 servos.
  virtual void setTorque(bool on) = 0;
  /// Leg lengths to move to (the actuators take about a second per mm on the real robot).
  virtual void commandLegLengths(const Morphology& morphology) = 0;
  /// Joint goals for the next period; returns when the period has passed.
  virtual void commandJoints(const std::array<LegAngles, 4>& goals) = 0;
  /// What the robot measured in the last period. @throws HardwareError when a link is lost
  virtual RobotReading read() = 0;
  /// Restarts the servos after a hardware error (reboot, reply level, torque off).
  virtual void rebootServos() = 0;
  /// After a lost link: true once every device answers again.
  virtual bool reconnect() = 0;
  /// True when time passes by itself (the physical robot); false when it advances only with the
  /// commands (simulation, an emulator in lockstep), so waiting would only waste time.
  virtual bool realTime() const = 0;
  /// Where the body is now, where the backend knows it without a reading (a simulation's ground
  /// truth): a walk's distance is measured from here. nullopt: from the walk's first pose.
  virtual std::optional<Eigen::Vector3d> bodyPosition() const { return std::nullopt; }
};

}  // namespace dyret
