#include "engine/sim/control_ticks.h"

#include <algorithm>
#include <cmath>

namespace dyret {

ControlTicks::ControlTicks(double rate_hz, double step_s) {
  steps_per_tick_ = 1.0 / (rate_hz * step_s);
  // 50 Hz at 1/300 s is 6 steps, not 5.999999999999999.
  if (std::abs(steps_per_tick_ - std::round(steps_per_tick_)) < 1e-9) {
    steps_per_tick_ = std::round(steps_per_tick_);
  }
  if (steps_per_tick_ <= 1.0) {
    steps_per_tick_ = 1.0;
    period_s_ = step_s;
  } else {
    period_s_ = 1.0 / rate_hz;
  }
}

int ControlTicks::nextTickSteps() {
  const auto at = [this](std::int64_t tick) {
    return std::llround(double(tick) * steps_per_tick_);
  };
  const long long steps = at(ticks_ + 1) - at(ticks_);
  ++ticks_;
  return static_cast<int>(std::max(1LL, steps));
}

}  // namespace dyret
