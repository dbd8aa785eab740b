#pragma once

#include <cstdint>

namespace dyret {

/// The controller's ticks on the physics' fixed step. The robot sends a pose every 1 / rate s,
/// which is seldom a whole number of steps (30 Hz at 1/250 s is 8.33): each tick lasts the steps
/// that bring the simulated time nearest to the tick's nominal end, k / rate. So the poses come
/// at the robot's rate at any step, within a step, and not at 31.25 Hz with 4 ms steps and 30.3
/// Hz with 1 ms ones (rounding every tick to 8 or 33 steps). A whole number of steps a tick (50
/// Hz at 1/250 s) is that number every tick; a rate above the physics' gets one step a tick.
class ControlTicks {
 public:
  ControlTicks(double rate_hz, double step_s);
  /// Physics steps of the next tick (at least 1); counts the tick.
  int nextTickSteps();
  /// The tick's nominal length (s): 1 / rate, or one step when the rate is above the physics'.
  double periodS() const { return period_s_; }

 private:
  double steps_per_tick_{1.0};  ///< may be fractional
  double period_s_{0.0};
  std::int64_t ticks_{0};
};

}  // namespace dyret
