#pragma once

#include "engine/core/config_field.h"
#include "engine/sim/sim_config.h"

namespace dyret {

/// The simulation's settings, described once (key, unit, range; the default is SimConfig{}'s):
/// the CLI's options, their checks and the JSON record of an evaluation's environment use it.
const ConfigFields<SimConfig>& simFields();

}  // namespace dyret
