#pragma once

namespace dyret {

/// One servo's own settings as its control table holds them (the emulator's servos, which the
/// host configures one by one); by default every servo runs on SimConfig's gains.
struct ServoSettings {
  bool torque_on{true};
  double p_gain{850.0};  ///< Position P/I/D Gain (84/82/80), control-table units
  double i_gain{0.0};
  double d_gain{0.0};
  /// Profile Velocity (112) in rad/s: the setpoint moves to the goal no faster; 0: a step.
  double profile_velocity_rad_per_s{0.0};
};

/// A Dynamixel's position loop for one physics step, in the engine's joint convention (the
/// controller's times the joint's axis sign): the profile's setpoint, the error outside the gear
/// backlash, the PWM duty. Both physics engines drive their servos' motors with it.
class ServoLoop {
 public:
  struct Output {
    double setpoint_rad{0.0};  ///< controller convention
    double target_rad{0.0};    ///< engine convention
    double duty{0.0};          ///< engine convention, -1..1
  };

  /// Starts at rest on `angle_rad` (controller convention).
  void reset(double angle_rad);
  /// @param goal_rad the goal (controller convention)
  /// @param sign the joint's axis sign (engine = sign x controller)
  /// @param position_rad the joint's angle now (engine convention)
  /// @param driven false: torque off (duty 0)
  Output advance(double goal_rad, double sign, double position_rad, const ServoSettings& settings,
                 double backlash_rad, bool driven, double dt_s);

 private:
  double setpoint_rad_{0.0};
  double integral_pulses_ms_{0.0};
  double previous_error_pulses_{0.0};
};

}  // namespace dyret
