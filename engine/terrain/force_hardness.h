// engine/terrain: the foot force sensors' "hardness" as the robot computes it
// (`dyret-facts.md` §8.2): per leg the peak of |Fx| + |Fy| + |Fz| over its last 600 samples
// (6 s at 100 Hz); the experiments use the front legs' sum.
#pragma once

#include <array>
#include <deque>
#include <optional>

#include <Eigen/Core>

namespace dyret {

/// The robot's `optoforceFeature`: each leg's peak, then the front legs' and all legs' sums.
struct HardnessFeatures {
  std::array<double, 4> leg_peak{};  ///< FL, FR, BR, BL, as the robot orders them
  double front{0.0};                 ///< FL + FR: "hardness"
  double all{0.0};
};

/// Keeps the last `window` samples of each leg's force and publishes the features as the
/// robot's node does: once every leg's window is full, after every leg has had a new sample.
class ForceHardnessExtractor {
 public:
  explicit ForceHardnessExtractor(int window = 600) : window_(window) {}

  /// A filtered force sample of one leg (index as in HardnessFeatures); returns the features
  /// when this sample completes a round in which every leg had one and the windows are full.
  std::optional<HardnessFeatures> add(int leg, const Eigen::Vector3d& force);
  /// The features now, if every window is full.
  std::optional<HardnessFeatures> current() const;

 private:
  int window_;
  std::array<std::deque<double>, 4> magnitudes_;
  std::array<bool, 4> fresh_{};
};

}  // namespace dyret
