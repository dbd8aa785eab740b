#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace dyret {

/// The four legs in the robot's own order (servo IDs, state messages, IK leg index): clockwise
/// seen from above, starting front left.
enum class Leg { kFrontLeft = 0, kFrontRight = 1, kBackRight = 2, kBackLeft = 3 };

inline constexpr std::array<Leg, 4> kAllLegs = {Leg::kFrontLeft, Leg::kFrontRight, Leg::kBackRight,
                                                Leg::kBackLeft};

constexpr int legIndex(Leg leg) {
  return static_cast<int>(leg);
}
constexpr bool isFrontLeg(Leg leg) {
  return leg == Leg::kFrontLeft || leg == Leg::kFrontRight;
}
constexpr bool isRightLeg(Leg leg) {
  return leg == Leg::kFrontRight || leg == Leg::kBackRight;
}

/// "FL", "FR", "BR", "BL".
std::string_view legCode(Leg leg);
/// "fl", "fr", "br", "bl": the URDF joint-name prefix.
std::string_view legPrefix(Leg leg);
/// Parses "FL"/"fl" (any case); nullopt otherwise.
std::optional<Leg> parseLeg(std::string_view text);

}  // namespace dyret
