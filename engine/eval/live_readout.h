#pragma once

#include <array>
#include <optional>
#include <string>

#include "engine/model/morphology.h"

namespace dyret {

/// Figures of the walk being shown, over the last few seconds.
struct LiveReadout {
  double time_s{0.0};
  double speed_m_per_min{0.0};
  double stability{0.0};
  std::optional<double> cost_of_transport;
  double power_w{0.0};
  double tilt_rad{0.0};
  bool fallen{false};
  bool walking{false};
  /// What the robot is doing when it is neither walking nor standing ("paused: fall",
  /// "EMERGENCY STOPPED: torque off"); shown instead of walking/standing when set.
  std::string status;
  bool alarm{false};  ///< the status is an alarm (shown in red)
  std::array<LegExtension, 4> extensions{};
};

}  // namespace dyret
