#include "engine/model/morphology.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/format.h"

namespace dyret {

namespace {

void checkWithin(double value, const ExtensionRange& range, Leg leg, const char* what) {
  if (!std::isfinite(value) || value < range.min_mm - 1e-9 || value > range.max_mm + 1e-9) {
    throw ConfigError(std::string("morphology: ") + what + " extension of leg " +
                      std::string(legCode(leg)) + " is " + formatNumber(value) + " mm, outside [" +
                      formatNumber(range.min_mm) + ", " + formatNumber(range.max_mm) + "] mm");
  }
}

}  // namespace

MorphologyLimits MorphologyLimits::fromModel(const RobotModel& model) {
  MorphologyLimits limits{{-1e300, 1e300}, {-1e300, 1e300}};
  for (const auto& leg : model.legs()) {
    limits.femur.min_mm = std::max(limits.femur.min_mm, leg.femur_extension.min_mm);
    limits.femur.max_mm = std::min(limits.femur.max_mm, leg.femur_extension.max_mm);
    limits.tibia.min_mm = std::max(limits.tibia.min_mm, leg.tibia_extension.min_mm);
    limits.tibia.max_mm = std::min(limits.tibia.max_mm, leg.tibia_extension.max_mm);
  }
  return limits;
}

Morphology Morphology::perLeg(const std::array<LegExtension, 4>& legs,
                              const MorphologyLimits& limits) {
  for (Leg leg : kAllLegs) {
    checkWithin(legs[legIndex(leg)].femur_mm, limits.femur, leg, "femur");
    checkWithin(legs[legIndex(leg)].tibia_mm, limits.tibia, leg, "tibia");
  }
  return Morphology(legs);
}

Morphology Morphology::uniform(double femur_mm, double tibia_mm, const MorphologyLimits& limits) {
  std::array<LegExtension, 4> legs;
  legs.fill(LegExtension{femur_mm, tibia_mm});
  return perLeg(legs, limits);
}

Morphology Morphology::fractionOfRange(double fraction, const MorphologyLimits& limits) {
  const auto at = [fraction](const ExtensionRange& r) {
    return r.min_mm + fraction * (r.max_mm - r.min_mm);
  };
  return uniform(at(limits.femur), at(limits.tibia), limits);
}

bool Morphology::isUniform() const {
  return std::all_of(legs_.begin(), legs_.end(),
                     [this](const LegExtension& e) { return e == legs_[0]; });
}

}  // namespace dyret
