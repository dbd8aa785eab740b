#pragma once

#include <array>
#include <string>

#include "engine/core/leg.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// Extension of one leg's telescopic femur and tibia beyond their base lengths (mm).
struct LegExtension {
  double femur_mm{0.0};
  double tibia_mm{0.0};
  bool operator==(const LegExtension&) const = default;
};

/// Femur and tibia extension ranges shared by all four legs (the DyRET hardware: 0..50, 0..95 mm).
struct MorphologyLimits {
  ExtensionRange femur{0.0, 50.0};
  ExtensionRange tibia{0.0, 95.0};
  bool operator==(const MorphologyLimits&) const = default;

  /// The limits of a model: the narrowest range over its four legs.
  static MorphologyLimits fromModel(const RobotModel& model);
};

/// The robot's body: per-leg femur and tibia extensions, always within the limits it was made with.
class Morphology {
 public:
  /// Shortest legs (no extension).
  Morphology() = default;

  /// @throws ConfigError naming the leg and the value when an extension is outside the limits
  /// or not finite.
  static Morphology perLeg(const std::array<LegExtension, 4>& legs, const MorphologyLimits& limits);
  static Morphology uniform(double femur_mm, double tibia_mm, const MorphologyLimits& limits);
  /// The same fraction of both ranges on every leg (the thesis' "tall" is 0.8).
  static Morphology fractionOfRange(double fraction, const MorphologyLimits& limits);

  const LegExtension& leg(Leg which) const { return legs_[legIndex(which)]; }
  const std::array<LegExtension, 4>& legs() const { return legs_; }
  /// True when every leg has the same extensions.
  bool isUniform() const;

  bool operator==(const Morphology&) const = default;

 private:
  explicit Morphology(const std::array<LegExtension, 4>& legs) : legs_(legs) {}
  std::array<LegExtension, 4> legs_{};
};

}  // namespace dyret
