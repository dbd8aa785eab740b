#include "engine/sim/depth_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/urdf_loader.h"
#include "engine/sim/bullet_world.h"
#include "engine/sim/surface.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

std::unique_ptr<PhysicsWorld> worldOn(const std::string& surface) {
  static const RobotModel model = loadRobotModel(test::bundledUrdf());
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 0.5;  // never stepped: only the ground is looked at
  return std::make_unique<BulletWorld>(model, Morphology{}, *findSurfacePreset(surface), 1,
                                        SimConfig{}, base, std::array<LegAngles, 4>{});
}

TEST(DepthCamera, TheCentreRaySeesFlatGroundAtItsDistance) {
  const auto world = worldOn("lab-carpet");
  DepthCameraSpec one_ray;
  one_ray.columns = one_ray.rows = 1;
  one_ray.depth_noise_per_m = 0.0;
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(0.3, -0.2, 0.4);
  std::mt19937_64 noise(1);
  const auto points = captureDepthFrame(*world, body, one_ray, noise);
  ASSERT_EQ(points.size(), 1U);
  // From 0.42 m up (the body at 0.4, the mount 0.02 above it), 70° below the horizontal.
  const double expected = 0.42 / std::sin(one_ray.pitch_down_rad);
  EXPECT_NEAR(points[0].z(), expected, 1e-9);
  EXPECT_NEAR(points[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(points[0].y(), 0.0, 1e-12);
}

TEST(DepthCamera, AFrameCoversTheGroundAheadAndFollowsTheBumps) {
  const auto flat = worldOn("lab-carpet");
  const auto gravel = worldOn("gravel");
  DepthCameraSpec spec;
  spec.depth_noise_per_m = 0.0;
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation().z() = 0.4;
  std::mt19937_64 noise(1);
  const auto on_flat = captureDepthFrame(*flat, body, spec, noise);
  EXPECT_EQ(on_flat.size(), static_cast<std::size_t>(spec.columns * spec.rows));
  // Each point, taken back to the world, lies on the ground it hit.
  Eigen::Matrix3d optical_to_body;
  const Eigen::Vector3d view(0.0, std::cos(spec.pitch_down_rad), -std::sin(spec.pitch_down_rad));
  optical_to_body << Eigen::Vector3d::UnitX(), view.cross(Eigen::Vector3d::UnitX()), view;
  for (const auto* world : {flat.get(), gravel.get()}) {
    const auto points = captureDepthFrame(*world, body, spec, noise);
    ASSERT_GT(points.size(), 2000U);
    double worst = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector3d w = body * (spec.mount_m + optical_to_body * p);
      worst = std::max(worst, std::abs(w.z() - world->groundHeightAt(w.x(), w.y())));
      EXPECT_GT(w.y(), 0.0);  // ahead of the body's centre
    }
    EXPECT_LT(worst, 2e-4);  // the march's last step, halved eight times
  }
}

TEST(DepthCamera, DepthNoiseGrowsWithTheSquareOfTheDistance) {
  const auto world = worldOn("lab-carpet");
  DepthCameraSpec one_ray;
  one_ray.columns = one_ray.rows = 1;
  for (const double height : {0.3, 0.6}) {
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.translation().z() = height - one_ray.mount_m.z();
    const double depth = height / std::sin(one_ray.pitch_down_rad);
    std::mt19937_64 noise(7);
    double sum_squares = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const double error = captureDepthFrame(*world, body, one_ray, noise)[0].z() - depth;
      sum_squares += error * error;
    }
    EXPECT_NEAR(std::sqrt(sum_squares / n), one_ray.depth_noise_per_m * depth * depth,
                0.05 * one_ray.depth_noise_per_m * depth * depth)
        << height;
  }
}

}  // namespace
}  // namespace dyret
