#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/sim/surface.h"

namespace dyret {

/// A shape to draw, in world coordinates (m).
struct SceneShape {
  Shape::Type type{Shape::Type::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};  ///< as Shape::size
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
  Eigen::Vector4f rgba{0.6F, 0.6F, 0.6F, 1.0F};
  int link{-1};  ///< index into RobotModel::links()
};

/// Everything a renderer needs for one frame; the simulation never knows who draws it.
struct SceneSnapshot {
  double time_s{0.0};
  std::vector<SceneShape> shapes;
  Eigen::Isometry3d base_pose{Eigen::Isometry3d::Identity()};
  std::vector<Eigen::Vector3d> contact_points;              ///< feet on the ground (world, m)
  std::array<std::vector<Eigen::Vector3d>, 4> foot_traces;  ///< recent foot positions per leg
  Surface surface;
  /// Ground heights for drawing rough ground: a grid of columns (x) by rows (y) from
  /// `ground_origin_m` (world x, y of the first sample); empty when flat.
  int ground_columns{0};
  int ground_rows{0};
  double ground_spacing_m{0.0};
  Eigen::Vector2d ground_origin_m{Eigen::Vector2d::Zero()};
  /// Shared, not copied: the grid never changes during a world's life and a snapshot is made
  /// 30 times a second for the GUI (a rough ground holds about 360 000 heights).
  std::shared_ptr<const std::vector<float>> ground_heights_m;
  /// A course's ground: rectangles of one surface each (world, m); empty on one surface.
  struct Patch {
    double x_min_m, x_max_m, y_min_m, y_max_m;
    Surface surface;
  };
  std::vector<Patch> ground_patches;
};

}  // namespace dyret
