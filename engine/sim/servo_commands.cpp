#include "engine/sim/servo_commands.h"

#include <algorithm>

namespace dyret {

ServoCommands::ServoCommands(const SimConfig& config, const std::array<LegAngles, 4>& angles,
                             const Morphology& morphology) {
  for (Leg leg : kAllLegs) {
    const auto l = std::size_t(legIndex(leg));
    const double q[3] = {angles[l].coxa_rad, angles[l].femur_rad, angles[l].tibia_rad};
    for (std::size_t j = 0; j < 3; ++j) {
      targets[l][j] = q[j];
      loops[l][j].reset(q[j]);
      settings[l][j].p_gain = config.servoPGain(j);
    }
    extension_goal_m[l] = extension_setpoint_m[l] = {morphology.leg(leg).femur_mm / 1000.0,
                                                     morphology.leg(leg).tibia_mm / 1000.0};
  }
  setVoltage(config.servos, config.voltage_v);
}

void ServoCommands::setJointTargets(const std::array<LegAngles, 4>& goals) {
  for (std::size_t l = 0; l < 4; ++l) {
    targets[l] = {goals[l].coxa_rad, goals[l].femur_rad, goals[l].tibia_rad};
  }
}

void ServoCommands::setExtensionTargets(const Morphology& morphology) {
  for (Leg leg : kAllLegs) {
    extension_goal_m[std::size_t(legIndex(leg))] = {morphology.leg(leg).femur_mm / 1000.0,
                                                    morphology.leg(leg).tibia_mm / 1000.0};
  }
}

void ServoCommands::setVoltage(const LegServos& leg_servos, double voltage_v) {
  servos = servoModels(leg_servos, voltage_v);
}

double ServoCommands::advanceExtension(int leg, int k, double speed_m_per_s, double dt_s) {
  double& setpoint = extension_setpoint_m[std::size_t(leg)][std::size_t(k)];
  const double most = speed_m_per_s * dt_s;
  setpoint +=
      std::clamp(extension_goal_m[std::size_t(leg)][std::size_t(k)] - setpoint, -most, most);
  return setpoint;
}

}  // namespace dyret
