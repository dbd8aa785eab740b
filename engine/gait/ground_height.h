#pragma once

#include "engine/model/morphology.h"

namespace dyret {

/// How high the ground is below a leg's coxa axis (mm, negative), from that leg's extensions.
struct GroundHeightRule {
  enum class Kind {
    kThesis,     ///< -430 - 0.8 (femur + tibia extension): the rule of papers P2-P4 (default)
    kDyret2019,  ///< -487.5 - (femur + tibia extension): the robot's controller from 2019-09
    kFixed,      ///< a fixed height
  };
  Kind kind{Kind::kThesis};
  double fixed_mm{0.0};

  static GroundHeightRule thesis() { return {}; }
  static GroundHeightRule dyret2019() { return {Kind::kDyret2019, 0.0}; }
  static GroundHeightRule fixed(double height_mm) { return {Kind::kFixed, height_mm}; }

  double heightMm(const LegExtension& extension) const;
  bool operator==(const GroundHeightRule&) const = default;
};

}  // namespace dyret
