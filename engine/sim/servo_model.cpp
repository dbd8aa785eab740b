#include "engine/sim/servo_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/angles.h"

namespace dyret {

namespace {

constexpr double kPulsesPerRad = 4096.0 / (2.0 * std::numbers::pi);
constexpr double kPwmLimit = 885.0;

}  // namespace

DcMotor fitDcMotor(const ServoSpec& spec) {
  const auto mean = [](double a, double b) { return 0.5 * (a + b); };
  DcMotor m;
  m.resistance_ohm = mean(12.0 / spec.stall_current_a_at_12v, 14.8 / spec.stall_current_a_at_14v8);
  m.back_emf_v_s_per_rad = mean(12.0 / rpmToRadPerSec(spec.no_load_rpm_at_12v),
                                14.8 / rpmToRadPerSec(spec.no_load_rpm_at_14v8));
  m.torque_constant_nm_per_a = mean(spec.stall_torque_nm_at_12v / spec.stall_current_a_at_12v,
                                    spec.stall_torque_nm_at_14v8 / spec.stall_current_a_at_14v8);
  return m;
}

double positionLoopDuty(double error_rad, double p_gain) {
  const double pwm = (p_gain / 128.0) * error_rad * kPulsesPerRad;
  return std::clamp(pwm / kPwmLimit, -1.0, 1.0);
}

double protocol2PGainFromProtocol1(double p_gain_register_28) {
  // The e-Manual's reading (Kp = P / 8, against an output of 1023). An oscilloscope measurement
  // of the firmware (Rhoban's BAM) found twice this; P2's measured walks fit this one (README).
  constexpr double kProtocol1OutputLimit = 1023.0;
  return p_gain_register_28 / 8.0 * 128.0 * kPwmLimit / kProtocol1OutputLimit;
}

double integralDerivativeDuty(double error_rad, double dt_s, double i_gain, double d_gain,
                              double& integral_pulses_ms, double& previous_error_pulses) {
  const double pulses = error_rad * kPulsesPerRad;
  const double ms = dt_s * 1000.0;
  integral_pulses_ms += pulses * ms;
  const double derivative = ms > 0.0 ? (pulses - previous_error_pulses) / ms : 0.0;
  previous_error_pulses = pulses;
  const double pwm = (i_gain / 65536.0) * integral_pulses_ms + (d_gain / 16.0) * derivative;
  return pwm / kPwmLimit;
}

ServoModel::ServoModel(const ServoSpec& spec, double voltage_v)
    : spec_(&spec), voltage_v_(voltage_v), motor_(fitDcMotor(spec)) {}

double ServoModel::torqueNm(double duty, double speed_rad_per_s) const {
  const double current =
      (duty * voltage_v_ - motor_.back_emf_v_s_per_rad * speed_rad_per_s) / motor_.resistance_ohm;
  return motor_.torque_constant_nm_per_a * current;
}

double ServoModel::maxTorqueNm(double speed_rad_per_s) const {
  return std::max(0.0, torqueNm(1.0, std::abs(speed_rad_per_s)));
}

double ServoModel::motorCurrentA(double torque_nm) const {
  return std::abs(torque_nm) / motor_.torque_constant_nm_per_a;
}

double ServoModel::supplyCurrentA(double torque_nm, double duty) const {
  return std::abs(duty) * motorCurrentA(torque_nm) + kIdleCurrentA;
}

double ServoModel::stallTorqueNm() const {
  return torqueNm(1.0, 0.0);
}

double ServoModel::backEmfDampingNmS() const {
  return motor_.torque_constant_nm_per_a * motor_.back_emf_v_s_per_rad / motor_.resistance_ohm;
}

double ServoModel::noLoadSpeedRadPerS() const {
  return voltage_v_ / motor_.back_emf_v_s_per_rad;
}

std::array<ServoModel, 3> servoModels(const LegServos& servos, double voltage_v) {
  return {ServoModel(*servos[0], voltage_v), ServoModel(*servos[1], voltage_v),
          ServoModel(*servos[2], voltage_v)};
}

void ServoThermalModel::advance(double current_a, double winding_resistance_ohm, double dt_s) {
  const double heating_w = current_a * current_a * winding_resistance_ohm;
  const double cooling_w = (temperature_c_ - ambient_c_) / kThermalResistanceKPerW;
  temperature_c_ += (heating_w - cooling_w) * dt_s / kHeatCapacityJPerK;
}

}  // namespace dyret
