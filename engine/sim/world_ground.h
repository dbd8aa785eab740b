#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "engine/sim/course_ground.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/sim/surface.h"
#include "engine/sim/terrain.h"

namespace dyret {

/// The ground of a world, engine-neutral: one surface (flat, or rough: a seeded heightfield
/// centred at the origin) or the patches of a course. Each physics engine builds its ground
/// bodies from it; height queries and the snapshot's ground come from it alone, so both engines
/// stand on the same heights.
class WorldGround {
 public:
  /// Side of the square of rough ground around the origin (m).
  static constexpr double kRoughSizeM = 12.0;

  WorldGround(const Surface& surface, std::uint64_t terrain_seed);
  /// @pre `course` has at least one patch
  explicit WorldGround(std::shared_ptr<const CourseGround> course);

  /// The surface at the origin (where the robot starts): a course's patch there.
  const Surface& surface() const { return surface_; }
  /// The course's ground; null on one surface.
  const CourseGround* course() const { return course_.get(); }
  /// One rough surface's heights; null when flat or on a course.
  const Heightfield* roughField() const { return rough_.get(); }

  /// Height of the ground under (x, y) (m), bilinear between samples.
  double heightAt(double x_m, double y_m) const;
  /// The lowest and the highest ground (m): (0, 0) when flat.
  std::pair<double, double> heightRange() const;
  /// Fills the snapshot's surface and ground fields.
  void describe(SceneSnapshot& scene) const;

 private:
  Surface surface_;
  std::shared_ptr<const CourseGround> course_;
  std::shared_ptr<const Heightfield> rough_;
};

}  // namespace dyret
