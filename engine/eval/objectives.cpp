#include "engine/eval/objectives.h"

#include <algorithm>
#include <cmath>

namespace dyret {

double populationStdDev(const std::vector<double>& values) {
  if (values.size() < 2) {
    return 0.0;
  }
  // Two-pass: the textbook form loses precision when the mean is large.
  double mean = 0.0;
  for (double v : values) {
    mean += v;
  }
  mean /= static_cast<double>(values.size());
  double sum_sq = 0.0;
  for (double v : values) {
    sum_sq += (v - mean) * (v - mean);
  }
  return std::sqrt(sum_sq / static_cast<double>(values.size()));
}

double stabilityObjective(const std::vector<ImuSample>& samples) {
  std::vector<double> roll, pitch, ax, ay, az;
  for (const ImuSample& s : samples) {
    roll.push_back(s.attitude.roll_rad);
    pitch.push_back(s.attitude.pitch_rad);
    ax.push_back(s.linear_acceleration_m_per_s2.x());
    ay.push_back(s.linear_acceleration_m_per_s2.y());
    az.push_back(s.linear_acceleration_m_per_s2.z());
  }
  const double angular = populationStdDev(roll) + populationStdDev(pitch);
  const double linear = populationStdDev(ax) + populationStdDev(ay) + populationStdDev(az);
  return std::max(kFallenStability, -angular - 0.02 * linear);
}

double speedMPerMin(double distance_m, double duration_s) {
  return duration_s > 0.0 ? distance_m / duration_s * 60.0 : 0.0;
}

std::optional<double> costOfTransport(double energy_j, double mass_kg, double distance_m) {
  if (distance_m < 1e-3 || mass_kg <= 0.0) {
    return std::nullopt;
  }
  return energy_j / (mass_kg * 9.81 * distance_m);
}

}  // namespace dyret
