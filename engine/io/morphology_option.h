#pragma once

#include <string>

#include "engine/model/morphology.h"

namespace dyret {

/// Reads a morphology given on a command line or in a form:
///   "short"               no extension (the thesis' short legs)
///   "tall"                80 % of both ranges (the thesis' tall legs)
///   "F,T"                 femur and tibia extension (mm) on every leg
///   "F,T,F,T,F,T,F,T"     per leg, in the order FL, FR, BR, BL
/// @throws ConfigError "<option>: <reason>"
Morphology parseMorphologyOption(const std::string& text, const MorphologyLimits& limits,
                                 const std::string& option_name = "--morphology");

}  // namespace dyret
