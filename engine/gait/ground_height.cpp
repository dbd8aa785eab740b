#include "engine/gait/ground_height.h"

namespace dyret {

double GroundHeightRule::heightMm(const LegExtension& extension) const {
  const double total = extension.femur_mm + extension.tibia_mm;
  switch (kind) {
    case Kind::kThesis:
      return -430.0 - 0.8 * total;
    case Kind::kDyret2019:
      return -487.5 - total;
    case Kind::kFixed:
      return fixed_mm;
  }
  return -430.0 - 0.8 * total;
}

}  // namespace dyret
