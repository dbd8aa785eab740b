#include "engine/core/leg.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace dyret {

std::string_view legCode(Leg leg) {
  static constexpr std::array<std::string_view, 4> kCodes = {"FL", "FR", "BR", "BL"};
  return kCodes[legIndex(leg)];
}

std::string_view legPrefix(Leg leg) {
  static constexpr std::array<std::string_view, 4> kPrefixes = {"fl", "fr", "br", "bl"};
  return kPrefixes[legIndex(leg)];
}

std::optional<Leg> parseLeg(std::string_view text) {
  std::string upper(text);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (Leg leg : kAllLegs) {
    if (upper == legCode(leg)) {
      return leg;
    }
  }
  return std::nullopt;
}

}  // namespace dyret
