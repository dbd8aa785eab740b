#include "app/cli/cli_support.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/eval/physics_factory.h"

namespace dyret::cli {

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option_name) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // Allow spaces around the numbers ("-80, 0, -485").
    part.erase(0, part.find_first_not_of(' '));
    part.erase(part.find_last_not_of(' ') + 1);
    double value = 0.0;
    const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || result.ec != std::errc() || result.ptr != part.data() + part.size() ||
        !std::isfinite(value)) {
      throw ConfigError(option_name + ": '" + excerpt(text) + "' is not three numbers X,Y,Z");
    }
    values.push_back(value);
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  if (values.size() != 3) {
    throw ConfigError(option_name + ": '" + excerpt(text) + "' is not three numbers X,Y,Z");
  }
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

CLI::Validator nonEmpty() {
  return CLI::Validator(
      [](const std::string& value) { return value.empty() ? std::string("must not be empty") : ""; },
      "NONEMPTY", "not empty");
}

void checkRange(double value, double min, double max, const std::string& option_name,
                const std::string& unit) {
  if (!std::isfinite(value) || value < min || value > max) {
    throw ConfigError(option_name + ": " + formatNumber(value) + " is outside [" +
                      formatNumber(min) + ", " + formatNumber(max) + "] " + unit);
  }
}

MorphologyLimits dyretLimits() {
  return MorphologyLimits{};
}

GaitFormat requireGaitFormat(const std::string& text) {
  const auto format = parseGaitFormat(text);
  if (!format) {
    throw ConfigError("--to: '" + excerpt(text) + "' is not yaml, json or dyret-ros");
  }
  return *format;
}

PhysicsEngine requirePhysicsOption(const std::string& text, const std::string& option_name) {
  const auto engine = parsePhysicsEngine(text);
  if (!engine) {
    throw ConfigError(option_name + ": '" + excerpt(text) + "' is not bullet or mujoco");
  }
  requirePhysicsEngine(*engine, option_name);
  return *engine;
}

StoredIndividual requireIndividual(const RunStore& store, const std::string& run, std::int64_t id) {
  const auto individual = store.individual(id);
  if (!individual) {
    throw ConfigError("--individual: run " + run + " has no individual " + std::to_string(id));
  }
  return *individual;
}

}  // namespace dyret::cli
