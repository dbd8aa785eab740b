#include "engine/terrain/plane_fit_roughness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dyret {
namespace {

/// A camera 0.4 m above a ground tilted by `tilt` rad, seen along z: a grid of points with
/// height noise of standard deviation `noise_m`, plus `outliers` points far off the plane.
std::vector<Eigen::Vector3d> groundCloud(double noise_m, int outliers, double tilt = 0.2,
                                         std::uint64_t seed = 3) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::uniform_real_distribution<double> far(0.05, 0.3);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 30; ++j) {
      const double x = -0.2 + 0.01 * i;
      const double y = -0.15 + 0.01 * j;
      points.emplace_back(x, y, 0.4 + std::tan(tilt) * x + noise(random));
    }
  }
  for (int k = 0; k < outliers; ++k) {
    points.emplace_back(0.0, 0.0, 0.4 - far(random));  // a leg in view, nearer the camera
  }
  return points;
}

TEST(PlaneFitRoughness, AFlatGroundHasNoRoughnessWhateverItsTilt) {
  const RoughnessFeatures f = planeFitRoughness(groundCloud(0.0, 0, 0.3));
  EXPECT_EQ(f.inliers, 1200);
  EXPECT_NEAR(f.mean_mm, 0.0, 1e-6);
  EXPECT_NEAR(f.mse_mm2, 0.0, 1e-9);
}

TEST(PlaneFitRoughness, NoiseOfKnownSpreadGivesItsMeanSquare) {
  // Gaussian height noise σ (vertical, on a 0.2 rad slope: σ·cos(0.2) off the plane): the
  // absolute distances have mean σ'·√(2/π) and mean square σ'².
  const double sigma = 0.004;
  const double off_plane_mm = 1000.0 * sigma * std::cos(0.2);
  const RoughnessFeatures f = planeFitRoughness(groundCloud(sigma, 0));
  // Nearly all within 35 mm of the plane RANSAC drew (three noisy points: a little tilted;
  // with nearly every point an inlier it stops after a draw or two, as PCL's does).
  EXPECT_GE(f.inliers, 1180);
  EXPECT_NEAR(f.mse_mm2, off_plane_mm * off_plane_mm, 0.1 * off_plane_mm * off_plane_mm);
  EXPECT_NEAR(f.mean_mm, off_plane_mm * std::sqrt(2.0 / M_PI), 0.1 * off_plane_mm);
  EXPECT_NEAR(f.sd_mm * f.sd_mm + f.mean_mm * f.mean_mm, f.mse_mm2, 1e-6);
}

TEST(PlaneFitRoughness, PointsBeyondTheThresholdAreNoPartOfIt) {
  const RoughnessFeatures clean = planeFitRoughness(groundCloud(0.002, 0));
  const RoughnessFeatures seen_leg = planeFitRoughness(groundCloud(0.002, 150));
  EXPECT_EQ(seen_leg.inliers, 1200);  // the 150 points 5-30 cm off are outliers
  EXPECT_NEAR(seen_leg.mse_mm2, clean.mse_mm2, 0.05 * clean.mse_mm2);
}

TEST(PlaneFitRoughness, RougherGroundIsRougher) {
  double last = -1.0;
  for (double sigma : {0.001, 0.003, 0.006, 0.01}) {
    const RoughnessFeatures f = planeFitRoughness(groundCloud(sigma, 0));
    EXPECT_GT(f.mse_mm2, last) << sigma;
    last = f.mse_mm2;
  }
}

TEST(PlaneFitRoughness, TooFewInliersOrPointsOutOfRangeGiveZeros) {
  EXPECT_FALSE(planeFitRoughness({}).valid());
  EXPECT_FALSE(planeFitRoughness({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}).valid());
  // z ≤ 1 mm (no return) and NaN are left out as the robot does.
  std::vector<Eigen::Vector3d> cloud = groundCloud(0.0, 0);
  const std::size_t kept = cloud.size();
  cloud.emplace_back(0.0, 0.0, 0.0);
  cloud.emplace_back(0.1, 0.1, std::nan(""));
  EXPECT_EQ(planeFitRoughness(cloud).inliers, static_cast<int>(kept));
}

TEST(PlaneFitRoughness, TheSameCloudAndSeedGiveTheSameBits) {
  const auto cloud = groundCloud(0.01, 100);
  const RoughnessFeatures a = planeFitRoughness(cloud);
  const RoughnessFeatures b = planeFitRoughness(cloud);
  EXPECT_EQ(a.mse_mm2, b.mse_mm2);
  EXPECT_EQ(a.inliers, b.inliers);
}

}  // namespace
}  // namespace dyret
