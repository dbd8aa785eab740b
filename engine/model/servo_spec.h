#pragma once

#include <algorithm>
#include <array>
#include <string_view>

namespace dyret {

/// Datasheet figures of a Dynamixel servo at two supply voltages; values in between and around
/// (10-16 V) follow the straight line through them, the usual servo model.
struct ServoSpec {
  std::string_view name;
  double stall_torque_nm_at_12v;
  double stall_torque_nm_at_14v8;
  double no_load_rpm_at_12v;
  double no_load_rpm_at_14v8;
  double stall_current_a_at_12v;
  double stall_current_a_at_14v8;
  /// The motor's rotor seen at the output shaft through the gears (kg m^2): the datasheets give
  /// none, so it is an identified value (SimConfig::servo_rotor_inertia).
  double rotor_inertia_kg_m2;

  static constexpr double interpolate(double at_12v, double at_14v8, double voltage_v) {
    return std::max(0.0, at_12v + (at_14v8 - at_12v) * (voltage_v - 12.0) / (14.8 - 12.0));
  }
  constexpr double stallTorqueNm(double voltage_v) const {
    return interpolate(stall_torque_nm_at_12v, stall_torque_nm_at_14v8, voltage_v);
  }
  constexpr double noLoadRpm(double voltage_v) const {
    return interpolate(no_load_rpm_at_12v, no_load_rpm_at_14v8, voltage_v);
  }
  constexpr double stallCurrentA(double voltage_v) const {
    return interpolate(stall_current_a_at_12v, stall_current_a_at_14v8, voltage_v);
  }
};

/// MX-64AT (thesis, P3 table): every joint of dyret-2018, the coxa of dyret-2019. Rotor inertia:
/// Rhoban's pendulum identification of the MX-64 (BAM, params/mx64/m1.json).
inline constexpr ServoSpec kMx64at{"MX-64AT", 6.0, 7.3, 63.0, 78.0, 4.1, 5.2, 0.01195};
/// MX-106 (datasheet values as given in the thesis brief): femur and tibia of dyret-2019. Rotor
/// inertia: the same identification (params/mx106/m1.json).
inline constexpr ServoSpec kMx106{"MX-106", 8.4, 10.0, 45.0, 55.0, 5.2, 6.3, 0.02661};

/// The servos a robot revision names, by name ("MX-64AT", "MX-64" is the same motor on the 2.0
/// firmware, "MX-106"); nullptr for any other name.
constexpr const ServoSpec* findServoSpec(std::string_view name) {
  if (name == "MX-64AT" || name == "MX-64") {
    return &kMx64at;
  }
  if (name == "MX-106") {
    return &kMx106;
  }
  return nullptr;
}

/// The servo of each joint of a leg: coxa, femur, tibia.
using LegServos = std::array<const ServoSpec*, 3>;

/// The servos of dyret-2019, the robot the hardware path drives and the library's default.
inline constexpr LegServos kDyret2019Servos{&kMx64at, &kMx106, &kMx106};

/// Index 0 coxa, 1 femur, 2 tibia, on dyret-2019.
constexpr const ServoSpec& servoForJoint(int joint_in_leg) {
  return *kDyret2019Servos[static_cast<unsigned>(joint_in_leg)];
}

/// The guideline hand-designed gaits kept to: servo speed under 25 rpm.
inline constexpr double kServoSpeedGuidelineRpm = 25.0;

}  // namespace dyret
