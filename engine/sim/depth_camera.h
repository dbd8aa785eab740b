// engine/sim: the RealSense D435 at the front of the body, looking down at the ground ahead
// (the robot's terrain camera, `dyret-facts.md` §8.1), as ray casts against the simulated
// ground: a point cloud in the camera's optical frame, with depth noise.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "engine/sim/physics_world.h"

namespace dyret {

struct DepthCameraSpec {
  /// Rays cast per frame (the D435's depth image is 848 × 480; a subsampled grid sees the same
  /// ground, and the inlier counts are compared as fractions of the image).
  int columns{64};
  int rows{36};
  static constexpr int kSensorPixels = 848 * 480;
  double horizontal_fov_rad{87.0 * 3.14159265358979 / 180.0};  ///< D435 depth field of view
  double vertical_fov_rad{58.0 * 3.14159265358979 / 180.0};
  double rate_hz{6.0};  ///< the robot's point cloud rate
  /// Where it sits on the body plate frame (x right, y forward, z up; m) and how far its view
  /// points below the horizontal. The mount's exact place is not in the robot's code: a
  /// choice, at the front plate, looking at the ground just ahead of the front feet.
  Eigen::Vector3d mount_m{0.0, 0.17, 0.02};
  double pitch_down_rad{70.0 * 3.14159265358979 / 180.0};
  /// Depth noise: stereo error grows with the square of the distance, σ = k · z² (k for
  /// 0.08 px subpixel accuracy, 50 mm baseline and a 447 px focal length: 0.0036 / m).
  double depth_noise_per_m{0.0036};
  double min_depth_m{0.105};  ///< nearer than the D435's minimum: no return
  double max_depth_m{10.0};
};

/// One frame: the ground points the rays hit, in the optical frame (x right, y down, z along
/// the view; m), as the camera's driver publishes them. Rays that miss return nothing.
std::vector<Eigen::Vector3d> captureDepthFrame(const PhysicsWorld& world,
                                               const Eigen::Isometry3d& body_pose,
                                               const DepthCameraSpec& spec, std::mt19937_64& noise);

}  // namespace dyret
