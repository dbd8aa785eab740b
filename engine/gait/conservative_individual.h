// engine/gait: the gait the robot kept while only its legs adapted (the thesis' P6): the
// "conservative individual" of the variable-complexity controller, with the air height and the
// spline scaling the robot's experiments gave each leg length (`dyret-facts.md` §8.3).
#pragma once

#include <optional>

#include "engine/gait/gait_params.h"

namespace dyret {

/// The conservative individual on the shortest legs: 0.2 Hz (0.25 Hz in the robot's sensor
/// walks), lift 0.15, ground points 50 / −80 mm, air points (0, 50, 50), (0, −15, 100),
/// (0, −80, 50) mm, wag phase 0.05, wag 25 × 75 mm, spline scaling 1.
VariableComplexityGait conservativeIndividual(double frequency_hz = 0.2);

/// The robot's spline scaling table (`getScaling`) for femur 0, 12.5, 25, 37.5, 50 mm and tibia
/// 0, 20, 40, 60, 80 mm of extension; nothing for any other lengths (the robot logs an error
/// there and uses 1.0).
std::optional<double> conservativeSplineScaling(double femur_extension_mm,
                                                double tibia_extension_mm);

/// The conservative individual for these leg extensions: the air points raised by
/// e = (femur + tibia) / 150 · 38 mm (e/2 on the first and last, e on the middle one) and the
/// spline scaled by the table (1.0 off the table, as on the robot).
VariableComplexityGait conservativeIndividualFor(double femur_extension_mm,
                                                 double tibia_extension_mm,
                                                 double frequency_hz = 0.2);

}  // namespace dyret
