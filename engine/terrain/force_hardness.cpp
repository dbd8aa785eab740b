#include "engine/terrain/force_hardness.h"

#include <algorithm>

#include "engine/core/demand.h"

namespace dyret {

std::optional<HardnessFeatures> ForceHardnessExtractor::add(int leg, const Eigen::Vector3d& force) {
  DYRET_DEMAND(leg >= 0 && leg < 4);
  auto& samples = magnitudes_[static_cast<std::size_t>(leg)];
  samples.push_back(force.cwiseAbs().sum());
  if (static_cast<int>(samples.size()) > window_) {
    samples.pop_front();
  }
  fresh_[static_cast<std::size_t>(leg)] = true;
  if (!std::all_of(fresh_.begin(), fresh_.end(), [](bool f) { return f; })) {
    return std::nullopt;
  }
  const std::optional<HardnessFeatures> features = current();
  if (features) {
    fresh_.fill(false);  // the next publication waits for a new sample of every leg
  }
  return features;
}

std::optional<HardnessFeatures> ForceHardnessExtractor::current() const {
  HardnessFeatures features;
  for (std::size_t leg = 0; leg < 4; ++leg) {
    if (static_cast<int>(magnitudes_[leg].size()) < window_) {
      return std::nullopt;
    }
    features.leg_peak[leg] = *std::max_element(magnitudes_[leg].begin(), magnitudes_[leg].end());
  }
  features.front = features.leg_peak[0] + features.leg_peak[1];
  features.all = features.front + features.leg_peak[2] + features.leg_peak[3];
  return features;
}

}  // namespace dyret
