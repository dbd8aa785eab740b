#pragma once

#include <array>

#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/sim/servo_loop.h"
#include "engine/sim/servo_model.h"
#include "engine/sim/sim_config.h"

namespace dyret {

/// What the 12 servos and the 8 leg actuators have been told, and the servos' own loops and
/// motors: the state each physics engine drives its joints from, kept alike in both.
struct ServoCommands {
  std::array<std::array<double, 3>, 4> targets{};  ///< goals, controller convention [leg][joint]
  std::array<std::array<ServoLoop, 3>, 4> loops{};
  std::array<std::array<ServoSettings, 3>, 4> settings{};
  std::array<std::array<double, 2>, 4> extension_goal_m{};      ///< [leg][femur, tibia]
  std::array<std::array<double, 2>, 4> extension_setpoint_m{};  ///< where the actuators are
  std::array<ServoModel, 3> servos{servoModels(kDyret2019Servos, kNominalSupplyV)};
  bool torque_enabled{true};

  /// At rest: the servos on these angles, on the config's gains and servos at its voltage, the
  /// actuators at these lengths.
  ServoCommands(const SimConfig& config, const std::array<LegAngles, 4>& angles,
                const Morphology& morphology);

  void setJointTargets(const std::array<LegAngles, 4>& goals);
  void setExtensionTargets(const Morphology& morphology);
  void setVoltage(const LegServos& leg_servos, double voltage_v);
  /// A servo drives only when both it and the whole robot have torque on.
  bool driven(int leg, int joint) const {
    return torque_enabled && settings[std::size_t(leg)][std::size_t(joint)].torque_on;
  }
  /// Moves an actuator's setpoint towards its goal at `speed` for `dt_s`; returns it (m).
  double advanceExtension(int leg, int k, double speed_m_per_s, double dt_s);
};

}  // namespace dyret
