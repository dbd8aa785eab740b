// Helpers shared by the dyret-cli commands: argument parsing with exit-code-2 errors.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/model/morphology.h"

namespace dyret::cli {

/// "X,Y,Z" as three finite numbers. @throws ConfigError naming the option.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option_name);

/// A finite number within [min, max]. @throws ConfigError naming the option.
void checkRange(double value, double min, double max, const std::string& option_name,
                const std::string& unit);

/// The bundled robot's morphology limits (50 / 95 mm).
MorphologyLimits dyretLimits();

}  // namespace dyret::cli
