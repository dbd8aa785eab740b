#include "engine/io/morphology_option.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/text_file.h"

namespace dyret {

Morphology parseMorphologyOption(const std::string& text, const MorphologyLimits& limits,
                                 const std::string& option_name) {
  if (text == "short") {
    return Morphology::fractionOfRange(0.0, limits);
  }
  if (text == "tall") {
    return Morphology::fractionOfRange(0.8, limits);
  }
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double value = 0.0;
    const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || result.ec != std::errc() || result.ptr != part.data() + part.size() ||
        !std::isfinite(value)) {
      throw ConfigError(option_name + ": '" + excerpt(text) +
                        "' is not short, tall, F,T or eight numbers F,T per leg (FL, FR, BR, BL)");
    }
    values.push_back(value);
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  try {
    if (values.size() == 2) {
      return Morphology::uniform(values[0], values[1], limits);
    }
    if (values.size() == 8) {
      std::array<LegExtension, 4> legs;
      for (int i = 0; i < 4; ++i) {
        legs[i] = LegExtension{values[2 * i], values[2 * i + 1]};
      }
      return Morphology::perLeg(legs, limits);
    }
  } catch (const ConfigError& e) {
    throw ConfigError(option_name + ": " + e.what());
  }
  throw ConfigError(option_name + ": expected 2 numbers (F,T) or 8 (per leg), got " +
                    std::to_string(values.size()));
}

}  // namespace dyret
