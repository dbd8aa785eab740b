// The servo and thermal models both physics engines drive their joints with.
#pragma once

#include <array>

#include "engine/model/servo_spec.h"

namespace dyret {

/// The DC motor behind a Dynamixel's gearbox, referred to the output shaft: winding resistance,
/// back-EMF constant and torque constant (the torque constant includes the gear's losses, so it
/// is below the back-EMF constant). Fitted to the datasheet's stall torque, stall current and
/// no-load speed at 12 V and 14.8 V: each constant is the mean of its two datasheet values
/// (R = V / I_stall, k_e = V / w_noload, k_t = tau_stall / I_stall).
struct DcMotor {
  double resistance_ohm{0.0};
  double back_emf_v_s_per_rad{0.0};
  double torque_constant_nm_per_a{0.0};
};
DcMotor fitDcMotor(const ServoSpec& spec);

/// The position loop of a Dynamixel MX (2.0) in position mode: PWM = K_P x error, K_P = P gain
/// (control table 84) / 128 per pulse of error (4096 pulses a turn), PWM limit 885 = 100 %.
/// Returns the duty cycle in [-1, 1].
double positionLoopDuty(double error_rad, double p_gain);
/// The MX firmware for Protocol 1.0 (the robot's until 2018-04-25) has its P gain in register 28,
/// Kp = P / 8 PWM counts per pulse, its output limited at 1023 (Max Torque, 100 %). Returns the
/// Protocol 2.0 P gain (84) with the same duty per pulse: P x 16 x 885 / 1023. That both
/// firmwares count PWM per pulse of error is our reading of the two control tables.
double protocol2PGainFromProtocol1(double p_gain_register_28);
/// The loop's I and D terms, K_I = I gain / 65536 and K_D = D gain / 16 per pulse, summed and
/// differenced per millisecond (the firmware's loop period is not documented; 1 ms is assumed).
/// `integral` and `previous_error` are the loop's memory (pulses); returns a duty cycle share.
double integralDerivativeDuty(double error_rad, double dt_s, double i_gain, double d_gain,
                              double& integral_pulses_ms, double& previous_error_pulses);

/// A Dynamixel servo at a supply voltage: its DC motor driven by a PWM duty cycle, so the
/// torque for a given duty, the torque-speed line and the stall torque all follow the supply.
class ServoModel {
 public:
  /// Idle (standby) current of one servo, A: an estimate, not a datasheet value.
  static constexpr double kIdleCurrentA = 0.1;

  ServoModel(const ServoSpec& spec, double voltage_v);

  /// Output torque at a duty cycle (-1..1) and shaft speed: k_t (d V - k_e w) / R (N m, signed).
  double torqueNm(double duty, double speed_rad_per_s) const;
  /// The most it gives at a speed (full duty towards the motion), never below 0 (N m).
  double maxTorqueNm(double speed_rad_per_s) const;
  /// Motor current for an output torque: |tau| / k_t (A).
  double motorCurrentA(double torque_nm) const;
  /// Current drawn from the supply: the PWM bridge passes the motor current for the duty's
  /// share of the time, plus the idle current (A).
  double supplyCurrentA(double torque_nm, double duty) const;
  /// V x supply current (W).
  double electricalPowerW(double torque_nm, double duty) const {
    return voltage_v_ * supplyCurrentA(torque_nm, duty);
  }

  double stallTorqueNm() const;
  double noLoadSpeedRadPerS() const;
  /// The back-EMF's damping, k_t k_e / R: how much torque each rad/s of speed takes away (N m s).
  double backEmfDampingNmS() const;
  double voltageV() const { return voltage_v_; }
  const DcMotor& motor() const { return motor_; }
  const ServoSpec& spec() const { return *spec_; }

 private:
  const ServoSpec* spec_;
  double voltage_v_;
  DcMotor motor_;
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
