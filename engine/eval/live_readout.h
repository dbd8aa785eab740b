#pragma once

#include <array>
#include <optional>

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
  std::array<LegExtension, 4> extensions{};
};

}  // namespace dyret
