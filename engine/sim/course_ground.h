#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/sim/course.h"

namespace dyret {

/// A rectangle of the ground of one surface (world frame, m), and the grid samples it spans.
struct GroundPatch {
  double x_min_m{0.0}, x_max_m{0.0}, y_min_m{0.0}, y_max_m{0.0};
  Surface surface;
  int first_column{0}, last_column{0};  ///< grid samples along x, inclusive
  int first_row{0}, last_row{0};        ///< grid samples along y, inclusive
};

/// The ground of a course around one place on it, as a world builds it: the course shifted so
/// that its position `start_m` lies at y = 0, heights on a regular grid and the patches of one
/// surface each. The heights come from the course's seed and the place on the course alone, so
/// grounds made at different places along one course agree where they overlap.
struct CourseGround {
  int columns{0}, rows{0};  ///< samples along x and y
  double spacing_m{0.05};
  double origin_x_m{0.0}, origin_y_m{0.0};              ///< world position of sample (0, 0)
  std::shared_ptr<const std::vector<float>> heights_m;  ///< row-major, x fastest
  float min_height_m{0.0F}, max_height_m{0.0F};
  std::vector<GroundPatch> patches;  ///< cover the grid, never overlap

  float heightSample(int column, int row) const {
    return (*heights_m)[static_cast<std::size_t>(row) * columns + column];
  }
  /// Ground height under (x, y) of the world, bilinear between samples (clamped to the grid).
  double heightAt(double x_m, double y_m) const;
  /// The patch under (x, y) of the world (the nearest at the grid's edge).
  const GroundPatch& patchAt(double x_m, double y_m) const;
};

/// How much of the course a ground holds around the robot's start (world frame, m): room for
/// one walk of the longest protocol in any direction the robot might drift.
struct GroundWindow {
  double x_min_m{-2.0}, x_max_m{2.0};
  double y_min_m{-1.5}, y_max_m{4.5};
};

/// The ground of `course` around course position `start_m`, its bumps from `seed`.
std::shared_ptr<const CourseGround> makeCourseGround(const Course& course, double start_m,
                                                     std::uint64_t seed,
                                                     const GroundWindow& window = {});

}  // namespace dyret
