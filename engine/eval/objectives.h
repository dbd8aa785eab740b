#pragma once

#include <optional>
#include <vector>

#include "engine/sim/imu_model.h"

namespace dyret {

/// Population standard deviation sqrt(E[x^2] - E[x]^2); 0 for fewer than two values.
double populationStdDev(const std::vector<double>& values);

/// Stability of the thesis (P3, P4): -(sd(roll) + sd(pitch)) - 0.02 (sd(ax) + sd(ay) + sd(az))
/// over the IMU samples of a walk; 0 is perfectly still. Never below -1 (the score of a fall).
double stabilityObjective(const std::vector<ImuSample>& samples);

/// Speed in m/min from a distance (m) and a duration (s).
double speedMPerMin(double distance_m, double duration_s);

/// Cost of transport E / (m g d); nullopt when the robot did not move.
std::optional<double> costOfTransport(double energy_j, double mass_kg, double distance_m);

/// The score of a fall, as the thesis: stability -1, speed 0.
inline constexpr double kFallenStability = -1.0;

}  // namespace dyret
