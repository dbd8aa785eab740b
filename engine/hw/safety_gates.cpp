#include "engine/hw/safety_gates.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "engine/core/format.h"
#include "engine/hw/mx_control_table.h"
#include "engine/model/servo_spec.h"

namespace dyret::hw {

namespace {

double& jointOf(LegAngles& a, int j) {
  return j == 0 ? a.coxa_rad : j == 1 ? a.femur_rad : a.tibia_rad;
}

const char* kJointNames[] = {"coxa", "femur", "tibia"};
const char* kLegNames[] = {"FL", "FR", "BR", "BL"};

std::string servoName(std::size_t i) {
  return "servo " + std::to_string(i) + " (" + kLegNames[i / 3] + " " + kJointNames[i % 3] + ")";
}

}  // namespace

CommandGate::CommandGate(const RobotModel& model, double voltage_v, double period_s) {
  for (int l = 0; l < 4; ++l) {
    const LegDescription& leg = model.legs()[std::size_t(l)];
    const int joints[3] = {leg.coxa_joint, leg.femur_joint, leg.tibia_joint};
    const double signs[3] = {leg.coxa_axis_sign, leg.femur_axis_sign, leg.tibia_axis_sign};
    for (int j = 0; j < 3; ++j) {
      const Joint& joint = model.joints()[std::size_t(joints[j])];
      // URDF position = sign * controller value.
      const double a = signs[j] * joint.lower;
      const double b = signs[j] * joint.upper;
      limits_[std::size_t(l)][std::size_t(j)] = {std::min(a, b), std::max(a, b)};
    }
  }
  for (int j = 0; j < 3; ++j) {
    const double rpm = servoForJoint(j).noLoadRpm(voltage_v);
    // A margin below the no-load speed, so rounding to servo counts never crosses it.
    max_step_rad_[std::size_t(j)] = 0.95 * rpm * 2.0 * std::numbers::pi / 60.0 * period_s;
  }
}

void CommandGate::start(const std::array<LegAngles, 4>& measured) {
  last_ = measured;
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const auto [lo, hi] = limits_[std::size_t(l)][std::size_t(j)];
      double& v = jointOf(last_[std::size_t(l)], j);
      v = std::clamp(v, lo, hi);
    }
  }
}

std::array<LegAngles, 4> CommandGate::filter(const std::array<LegAngles, 4>& wanted) {
  std::array<LegAngles, 4> out = wanted;
  ramping_ = false;
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const auto [lo, hi] = limits_[std::size_t(l)][std::size_t(j)];
      double& v = jointOf(out[std::size_t(l)], j);
      if (v < lo || v > hi) {
        v = std::clamp(v, lo, hi);
        ++counts_.clamped_to_limits;
      }
      const double previous = jointOf(last_[std::size_t(l)], j);
      const double step = max_step_rad_[std::size_t(j)];
      if (std::abs(v - previous) > step) {
        v = previous + std::clamp(v - previous, -step, step);
        ++counts_.slowed_to_speed_limit;
        ramping_ = true;
      }
    }
  }
  last_ = out;
  return out;
}

double hottestServoC(const RobotReading& r) {
  return *std::max_element(r.temperature_c.begin(), r.temperature_c.end());
}

std::optional<GateProblem> checkReading(const RobotReading& r, const SafetyLimits& limits) {
  for (std::size_t i = 0; i < r.temperature_c.size(); ++i) {
    if (r.temperature_c[i] > limits.overheat_c) {
      return GateProblem{GateProblem::Kind::kOverheat,
                         servoName(i) + " at " + formatFixed(r.temperature_c[i], 0) + " C (limit " +
                             formatFixed(limits.overheat_c, 0) + " C)"};
    }
  }
  for (std::size_t i = 0; i < r.hardware_error.size(); ++i) {
    if (r.hardware_error[i] != 0 || (r.servo_error[i] & 0x80) != 0) {
      std::string bits;
      const std::uint8_t e = r.hardware_error[i];
      if (e & mx::kInputVoltageError)
        bits += " input-voltage";
      if (e & mx::kOverheatingError)
        bits += " overheating";
      if (e & mx::kMotorEncoderError)
        bits += " encoder";
      if (e & mx::kElectricalShockError)
        bits += " electrical-shock";
      if (e & mx::kOverloadError)
        bits += " overload";
      if (bits.empty())
        bits = " alert";
      return GateProblem{GateProblem::Kind::kHardwareError,
                         servoName(i) + " reports a hardware error:" + bits + " (status 0x" +
                             [e] {
                               char hex[3];
                               std::snprintf(hex, sizeof hex, "%02X", e);
                               return std::string(hex);
                             }() +
                             ")"};
    }
  }
  static const char* kActuators[] = {"FL femur", "FL tibia", "FR femur", "FR tibia",
                                     "BR femur", "BR tibia", "BL femur", "BL tibia"};
  for (std::size_t i = 0; i < r.actuator_status.size(); ++i) {
    if (r.actuator_status[i] == 2) {
      const LegExtension& e = r.leg_length_mm[i / 2];
      return GateProblem{GateProblem::Kind::kStuckActuator,
                         std::string(kActuators[i]) + " actuator stuck at " +
                             formatFixed(i % 2 == 0 ? e.femur_mm : e.tibia_mm, 1) + " mm"};
    }
  }
  return std::nullopt;
}

std::optional<std::string> voltageWarning(const RobotReading& r, const SafetyLimits& limits) {
  for (std::size_t i = 0; i < r.voltage_v.size(); ++i) {
    if (r.voltage_v[i] < limits.voltage_min_v - 1e-9 ||
        r.voltage_v[i] > limits.voltage_max_v + 1e-9) {
      return servoName(i) + " supply at " + formatFixed(r.voltage_v[i], 1) + " V (range " +
             formatFixed(limits.voltage_min_v, 1) + "-" + formatFixed(limits.voltage_max_v, 1) +
             " V)";
    }
  }
  return std::nullopt;
}

}  // namespace dyret::hw
