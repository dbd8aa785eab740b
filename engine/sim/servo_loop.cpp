#include "engine/sim/servo_loop.h"

#include <algorithm>
#include <cmath>

#include "engine/sim/servo_model.h"

namespace dyret {

void ServoLoop::reset(double angle_rad) {
  setpoint_rad_ = angle_rad;
  integral_pulses_ms_ = 0.0;
  previous_error_pulses_ = 0.0;
}

ServoLoop::Output ServoLoop::advance(double goal_rad, double sign, double position_rad,
                                     const ServoSettings& settings, double backlash_rad,
                                     bool driven, double dt_s) {
  // With a Profile Velocity the goal is reached along a setpoint that moves no faster.
  if (settings.profile_velocity_rad_per_s > 0.0) {
    const double most = settings.profile_velocity_rad_per_s * dt_s;
    setpoint_rad_ += std::clamp(goal_rad - setpoint_rad_, -most, most);
  } else {
    setpoint_rad_ = goal_rad;
  }
  Output out;
  out.setpoint_rad = setpoint_rad_;
  out.target_rad = sign * setpoint_rad_;
  const double error = out.target_rad - position_rad;
  const double half_backlash = 0.5 * backlash_rad;
  const double engaged = std::copysign(std::max(std::abs(error) - half_backlash, 0.0), error);
  double duty = driven ? positionLoopDuty(engaged, settings.p_gain) : 0.0;
  if (driven && (settings.i_gain != 0.0 || settings.d_gain != 0.0)) {
    duty = std::clamp(duty + integralDerivativeDuty(engaged, dt_s, settings.i_gain, settings.d_gain,
                                                    integral_pulses_ms_, previous_error_pulses_),
                      -1.0, 1.0);
  }
  out.duty = duty;
  return out;
}

}  // namespace dyret
