// engine/sim: the Bullet world built from a RobotModel and a Morphology, the servo, power, IMU
// and thermal models, surfaces, fixed-step deterministic stepping and the renderer-neutral
// SceneSnapshot. Bullet is included only in physics_world.cpp and bullet_conversions.h.
// Depends on core/, model/, kinematics/, gait/ and Eigen.
#pragma once

#include <array>

#include "engine/model/servo_spec.h"

namespace dyret {

/// A Dynamixel servo at a supply voltage: the torque it can give at a speed, the current and
/// electrical power it draws for a torque, a first-order temperature estimate.
class ServoModel {
 public:
  /// Idle (standby) current of one servo, A: an estimate, not a datasheet value.
  static constexpr double kIdleCurrentA = 0.1;

  ServoModel(const ServoSpec& spec, double voltage_v);

  /// tau_max(w) = tau_stall(V) (1 - |w| / w_noload(V)), never below 0 (N m).
  double maxTorqueNm(double speed_rad_per_s) const;
  /// |tau| / k_t + idle current, k_t = stall torque / stall current (A).
  double currentA(double torque_nm) const;
  /// V * current (W).
  double electricalPowerW(double torque_nm) const { return voltage_v_ * currentA(torque_nm); }

  double stallTorqueNm() const { return stall_torque_nm_; }
  double noLoadSpeedRadPerS() const { return no_load_rad_per_s_; }
  double voltageV() const { return voltage_v_; }
  const ServoSpec& spec() const { return *spec_; }

 private:
  const ServoSpec* spec_;
  double voltage_v_;
  double stall_torque_nm_;
  double no_load_rad_per_s_;
  double torque_constant_nm_per_a_;
};

/// The models of a leg's three servos (coxa, femur, tibia) at a voltage.
std::array<ServoModel, 3> servoModels(const LegServos& servos, double voltage_v);

/// Winding temperature from copper losses, first order: C dT/dt = I^2 R - (T - T_ambient) / R_th.
/// The constants are rough estimates for an MX-106-sized servo, not datasheet values.
class ServoThermalModel {
 public:
  ServoThermalModel() = default;
  explicit ServoThermalModel(double ambient_c) : ambient_c_(ambient_c), temperature_c_(ambient_c) {}
  void advance(double current_a, double winding_resistance_ohm, double dt_s);
  double temperatureC() const { return temperature_c_; }

 private:
  static constexpr double kThermalResistanceKPerW = 6.0;
  static constexpr double kHeatCapacityJPerK = 40.0;
  double ambient_c_{25.0};
  double temperature_c_{25.0};
};

}  // namespace dyret
