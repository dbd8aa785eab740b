// engine/terrain: the depth camera's roughness feature as the robot computes it
// (`dyret-facts.md` §8.1): a RANSAC plane through the point cloud, then the inliers' distances
// to that plane.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace dyret {

struct PlaneFitOptions {
  double distance_threshold_m{0.035};  ///< an inlier is this close to the plane (the robot: 35 mm)
  /// RANSAC draws of three points at most, and the chance of having drawn three inliers once
  /// at which it stops early (PCL's SACSegmentation defaults, which the robot's node keeps).
  int max_iterations{50};
  double probability{0.99};
  int min_inliers{5};     ///< fewer: all features are zero, as the robot publishes
  std::uint64_t seed{1};  ///< the draws' seed: the same cloud gives the same features
};

/// The robot's `realsenseFeature`: [mean, MSE, SD, inlier count] of the inliers' distances to
/// the fitted plane, in mm. MSE is what the experiments use as "roughness".
struct RoughnessFeatures {
  double mean_mm{0.0};
  double mse_mm2{0.0};
  double sd_mm{0.0};
  int inliers{0};
  bool valid() const { return inliers > 0; }
};

/// Fits the plane with RANSAC (the most inliers wins), refines it by least squares over those
/// inliers (PCL's optimised coefficients), and measures the inliers' absolute distances to it.
/// Points with z outside (0.001, 10000) m, as the robot keeps them, are left out first: the
/// cloud is in the camera's frame, z along its view.
RoughnessFeatures planeFitRoughness(const std::vector<Eigen::Vector3d>& camera_points,
                                    const PlaneFitOptions& options = {});

}  // namespace dyret
