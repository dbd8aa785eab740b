#pragma once

#include <array>
#include <optional>
#include <string>

#include "engine/eval/robot_backend.h"
#include "engine/model/robot_model.h"

namespace dyret::hw {

/// The thresholds of the safety gates (dyret-facts.md §6.4).
struct SafetyLimits {
  double overheat_c{70.0};     ///< a servo above this invalidates the evaluation ...
  double cooldown_to_c{50.0};  ///< ... and the robot rests limp until every servo is below this
  double voltage_min_v{11.1};  ///< outside this range: a warning
  double voltage_max_v{14.8};
  double leg_length_timeout_s{90.0};
  double leg_length_tolerance_mm{1.0};
};

/// Counts of what the command gate changed.
struct GateCounts {
  long clamped_to_limits{0};
  long slowed_to_speed_limit{0};
  long held_unreachable{0};
};

/// The last gate before the servos: every joint goal is clamped to the model's joint limits and
/// moves at most the servo's no-load speed (at the supply voltage) per control period. Never
/// optional: the supervisor sends nothing that did not pass through it.
class CommandGate {
 public:
  CommandGate(const RobotModel& model, double voltage_v, double period_s);
  /// Starts from where the joints are (after torque on): the first goals ramp from here.
  void start(const std::array<LegAngles, 4>& measured);
  std::array<LegAngles, 4> filter(const std::array<LegAngles, 4>& wanted);
  /// A leg whose IK target was out of reach keeps its last goal (counted).
  void holdUnreachable(int legs) { counts_.held_unreachable += legs; }
  const GateCounts& counts() const { return counts_; }
  /// True when the last filter() had to slow a joint: the goals are still ramping.
  bool ramping() const { return ramping_; }
  const std::array<LegAngles, 4>& lastGoals() const { return last_; }
  /// Limits of joint `j` (0 coxa, 1 femur, 2 tibia) of leg `l` in the controller convention.
  std::pair<double, double> limits(int l, int j) const { return limits_[l][j]; }
  double maxStepRad(int j) const { return max_step_rad_[j]; }

 private:
  std::array<std::array<std::pair<double, double>, 3>, 4> limits_{};
  std::array<double, 3> max_step_rad_{};
  std::array<LegAngles, 4> last_{};
  GateCounts counts_;
  bool ramping_{false};
};

/// A problem a reading shows, as the supervisor reports and records it.
struct GateProblem {
  enum class Kind { kOverheat, kHardwareError, kStuckActuator };
  Kind kind;
  std::string reason;  ///< with the sensor values
};

/// The first problem in a reading, if any: a servo above the overheat limit, hardware-error bits
/// (or the alert bit), a stuck leg-length actuator.
std::optional<GateProblem> checkReading(const RobotReading& reading, const SafetyLimits& limits);
/// "servo 4 at 10.9 V" when a supply voltage is outside the range.
std::optional<std::string> voltageWarning(const RobotReading& reading, const SafetyLimits& limits);
double hottestServoC(const RobotReading& reading);

}  // namespace dyret::hw
