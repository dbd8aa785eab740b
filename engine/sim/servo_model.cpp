#include "engine/sim/servo_model.h"

#include <algorithm>
#include <cmath>

#include "engine/core/angles.h"

namespace dyret {

ServoModel::ServoModel(const ServoSpec& spec, double voltage_v)
    : spec_(&spec),
      voltage_v_(voltage_v),
      stall_torque_nm_(spec.stallTorqueNm(voltage_v)),
      no_load_rad_per_s_(rpmToRadPerSec(spec.noLoadRpm(voltage_v))),
      torque_constant_nm_per_a_(spec.stallTorqueNm(voltage_v) /
                                std::max(spec.stallCurrentA(voltage_v), 1e-9)) {}

double ServoModel::maxTorqueNm(double speed_rad_per_s) const {
  if (no_load_rad_per_s_ <= 0.0) {
    return 0.0;
  }
  return std::max(0.0, stall_torque_nm_ * (1.0 - std::abs(speed_rad_per_s) / no_load_rad_per_s_));
}

double ServoModel::currentA(double torque_nm) const {
  return std::abs(torque_nm) / torque_constant_nm_per_a_ + kIdleCurrentA;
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
