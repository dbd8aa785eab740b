#pragma once

// Internal to io/: reads a DyRET ROS gait configuration document.

#include <yaml-cpp/yaml.h>

#include <string>

#include "engine/io/gait_file.h"

namespace dyret {

/// @throws ConfigError naming the file, line and parameter.
GaitFile readDyretRos(const YAML::Node& document, const std::string& source,
                      const MorphologyLimits& limits);

}  // namespace dyret
