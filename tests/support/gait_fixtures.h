#pragma once

#include "engine/gait/gait_params.h"

namespace dyret::test {

/// The default high-level gait with the body held still: the feet's paths alone.
inline HighLevelGait gaitWithoutWag() {
  HighLevelGait gait;
  gait.wag_amplitude_x_mm = 0.0;
  gait.wag_amplitude_y_mm = 0.0;
  return gait;
}

}  // namespace dyret::test
