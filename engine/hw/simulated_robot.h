#pragma once

#include <memory>
#include <optional>

#include "engine/eval/robot_backend.h"
#include "engine/model/robot_model.h"
#include "engine/sim/control_ticks.h"
#include "engine/sim/physics_world.h"
#include "engine/sim/sensor_suite.h"
#include "engine/sim/sim_config.h"
#include "engine/sim/surface.h"

namespace dyret::hw {

/// DyRET in the Bullet simulation behind the RobotBackend interface (the legs as prismatic
/// joints that move at the model's actuator speed). The emulator serves it over the real byte
/// protocols; tests drive the supervisor with it directly.
class SimulatedRobot : public RobotBackend {
 public:
  /// `servos`: the robot revision's (the hardware path drives dyret-2019).
  SimulatedRobot(const RobotModel& model, const Surface& surface, double voltage_v,
                 std::uint64_t noise_seed, const LegServos& servos = kDyret2019Servos);
  ~SimulatedRobot() override;

  std::string name() const override { return "simulation"; }
  double controlPeriodS() const override;
  void setTorque(bool on) override;
  void commandLegLengths(const Morphology& morphology) override;
  void commandJoints(const std::array<LegAngles, 4>& goals) override;
  RobotReading read() override;
  void rebootServos() override {}
  bool reconnect() override { return true; }
  bool realTime() const override { return false; }

  /// Puts the robot upright at the start of the track with its legs at the lengths they have,
  /// the joints at `angles` (what an operator does before a walk). The sensors start afresh.
  void place(const std::array<LegAngles, 4>& angles);
  /// One servo's torque, gains and profile (servo index in leg order), kept over placements.
  void setServoSettings(int leg, int joint, const ServoSettings& settings);
  /// Keeps the body on its stand (until the next placement) or lets it go.
  void holdOnStand(bool held) { world_->setBaseHeld(held); }
  /// A shove on the body (N, world) for the next periods; zero ends it.
  void push(const Eigen::Vector3d& force_n);
  const PhysicsWorld& world() const { return *world_; }

 private:
  const RobotModel& model_;
  Surface surface_;
  SimConfig config_;
  std::uint64_t noise_seed_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<SensorSuite> sensors_;
  Morphology goal_lengths_;
  bool torque_on_{true};
  std::array<std::array<std::optional<ServoSettings>, 3>, 4> servo_settings_{};
  ControlTicks ticks_{config_.control_rate_hz, config_.time_step_s};  ///< restarted with each world
};

}  // namespace dyret::hw
