#pragma once

#include "engine/core/leg.h"

namespace dyret {

enum class WalkDirection { kForward, kReverse };

/// Phase offset of each leg (periods): forward FL 0, FR 0.5, BR 0.75, BL 0.25, a lateral-sequence
/// four-beat walk that lifts BR, FR, BL, FL a quarter period apart; reverse FL 0.75, FR 0.25,
/// BR 0, BL 0.5.
double legPhaseOffset(Leg leg, WalkDirection direction);

/// frac(gait_phase + offset) in [0, 1).
double legPhase(Leg leg, double gait_phase, WalkDirection direction);

/// The legs in the order they lift, starting from gait phase 0, for a lift duration.
struct LiftOrder {
  Leg legs[4];
  double lift_phase[4];  ///< gait phase in [0, 1) at which each leg lifts
};
LiftOrder liftOrder(double lift_duration, WalkDirection direction);

}  // namespace dyret
