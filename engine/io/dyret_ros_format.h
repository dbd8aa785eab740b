#pragma once

#include <string>

#include "engine/io/gait_file.h"

namespace dyret {

/// The DyRET robot's own gait configuration (dyret_controller's ConfigureGait request): gaitType,
/// parallel gaitParameterName[] / gaitParameterValue[] with the controller's names, femurLengths[]
/// and tibiaLengths[] (one value for all legs, or FL, FR, BR, BL), as YAML.
std::string formatDyretRos(const GaitFile& file);

}  // namespace dyret
