#include "engine/sim/depth_camera.h"

#include <cmath>

namespace dyret {

namespace {

/// Where the ray o + t·d first meets the ground, t in metres along it; negative: it does not
/// within `max_t`. The hit lies between the planes of the highest and the lowest ground, so
/// the search marches (5 mm) only there and then halves the last step.
double groundHit(const PhysicsWorld& world, double low, double high, const Eigen::Vector3d& o,
                 const Eigen::Vector3d& d, double max_t) {
  if (d.z() >= -1e-9) {
    return -1.0;  // looking up or along the ground
  }
  const auto above = [&](double t) {
    const Eigen::Vector3d p = o + t * d;
    return p.z() - world.groundHeightAt(p.x(), p.y());
  };
  const double t_first = std::max(0.0, (o.z() - high) / -d.z());
  const double t_last = (o.z() - low) / -d.z();
  if (t_first > max_t) {
    return -1.0;
  }
  if (high - low < 1e-9) {
    return t_first;  // flat
  }
  constexpr double kStep = 0.005;
  double a = t_first;
  double fa = above(a);
  if (fa <= 0.0) {
    return a;
  }
  for (double b = a + kStep;; b += kStep) {
    b = std::min(b, t_last);
    const double fb = above(b);
    if (fb <= 0.0) {
      for (int i = 0; i < 8; ++i) {
        const double m = 0.5 * (a + b);
        (above(m) > 0.0 ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    if (b >= t_last) {
      return b;
    }
    a = b;
  }
}

}  // namespace

std::vector<Eigen::Vector3d> captureDepthFrame(const PhysicsWorld& world,
                                               const Eigen::Isometry3d& body_pose,
                                               const DepthCameraSpec& spec,
                                               std::mt19937_64& noise) {
  // The optical frame on the body: z (view) forward and down by the pitch, x right, y down.
  const Eigen::Vector3d view_body(0.0, std::cos(spec.pitch_down_rad),
                                  -std::sin(spec.pitch_down_rad));
  const Eigen::Vector3d right_body(1.0, 0.0, 0.0);
  const Eigen::Vector3d down_body = view_body.cross(right_body);  // image y
  Eigen::Matrix3d optical_to_body;
  optical_to_body.col(0) = right_body;
  optical_to_body.col(1) = down_body;
  optical_to_body.col(2) = view_body;
  const Eigen::Matrix3d optical_to_world = body_pose.linear() * optical_to_body;
  const Eigen::Vector3d origin = body_pose * spec.mount_m;
  const auto [low, high] = world.groundHeightRange();
  std::normal_distribution<double> unit(0.0, 1.0);

  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(spec.columns * spec.rows));
  const double tan_h = std::tan(0.5 * spec.horizontal_fov_rad);
  const double tan_v = std::tan(0.5 * spec.vertical_fov_rad);
  for (int row = 0; row < spec.rows; ++row) {
    for (int column = 0; column < spec.columns; ++column) {
      // A pinhole ray through the pixel's centre, z = 1.
      const double x = tan_h * (2.0 * (column + 0.5) / spec.columns - 1.0);
      const double y = tan_v * (2.0 * (row + 0.5) / spec.rows - 1.0);
      const Eigen::Vector3d ray_optical(x, y, 1.0);
      const Eigen::Vector3d ray_world = (optical_to_world * ray_optical).normalized();
      const double t =
          groundHit(world, low, high, origin, ray_world, spec.max_depth_m * ray_optical.norm());
      if (t < 0.0) {
        continue;
      }
      // Depth is along the view (z), as a depth image holds it; the noise moves the point
      // along its ray.
      const double depth = t / ray_optical.norm();
      if (depth < spec.min_depth_m || depth > spec.max_depth_m) {
        continue;
      }
      const double noisy = depth + spec.depth_noise_per_m * depth * depth * unit(noise);
      points.push_back(ray_optical * noisy);
    }
  }
  return points;
}

}  // namespace dyret
