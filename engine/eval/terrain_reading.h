// engine/eval: what the robot's terrain sensors publish (the depth camera's roughness, the foot
// forces' hardness; engine/terrain computes both) and what a walk reports of them. The
// simulation's sensors (terrain_sensing) and the robot's feature stream deliver the same.
#pragma once

#include <optional>

#include "engine/sim/depth_camera.h"
#include "engine/terrain/plane_fit_roughness.h"

namespace dyret {

/// What the terrain sensors published at one instant: a point-cloud frame's features, or the
/// foot forces' hardness (the front legs' peak sum), as the robot's two nodes publish them.
struct TerrainReading {
  double time_s{0.0};
  std::optional<RoughnessFeatures> roughness;
  double inlier_fraction{0.0};  ///< of the frame's pixels (rays), with `roughness`
  std::optional<double> hardness;
};

/// A walk's terrain features as the robot's experiments computed them (`dyret-facts.md` §8.3):
/// roughness = the mean MSE of the frames with more than 30 000 inliers (of 848 × 480 pixels),
/// 0 when there are fewer than 30 such frames; hardness = the mean of the front legs' peaks.
struct TerrainSummary {
  int frames{0};
  int frames_counted{0};
  double roughness_mse_mm2{0.0};
  int hardness_readings{0};
  double hardness{0.0};
};

/// Averages the readings of a walk.
class TerrainSummariser {
 public:
  static constexpr double kCountedInlierFraction = 30000.0 / DepthCameraSpec::kSensorPixels;
  static constexpr int kMinCountedFrames = 30;
  void add(const TerrainReading& reading);
  /// Nothing was published (the robot senses no terrain).
  bool empty() const { return frames_ == 0 && hardness_n_ == 0; }
  TerrainSummary summary() const;

 private:
  int frames_{0};
  int counted_{0};
  double mse_sum_{0.0};
  int hardness_n_{0};
  double hardness_sum_{0.0};
};

}  // namespace dyret
