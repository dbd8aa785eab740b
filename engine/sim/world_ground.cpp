#include "engine/sim/world_ground.h"

#include <algorithm>

#include "engine/core/demand.h"

namespace dyret {

namespace {

const Surface& surfaceAtOrigin(const std::shared_ptr<const CourseGround>& ground) {
  DYRET_DEMAND(ground != nullptr && !ground->patches.empty());
  return ground->patchAt(0.0, 0.0).surface;
}

}  // namespace

WorldGround::WorldGround(const Surface& surface, std::uint64_t terrain_seed) : surface_(surface) {
  if (surface.roughness_rms_m > 0.0) {
    // Four samples a bump, but no finer than 1 cm nor coarser than 5 cm.
    const double spacing = std::clamp(surface.roughness_wavelength_m / 4.0, 0.01, 0.05);
    rough_ = sharedHeightfield(kRoughSizeM, spacing, surface.roughness_rms_m,
                               surface.roughness_wavelength_m, terrain_seed);
  }
}

WorldGround::WorldGround(std::shared_ptr<const CourseGround> course)
    : surface_(surfaceAtOrigin(course)), course_(std::move(course)) {}

double WorldGround::heightAt(double x_m, double y_m) const {
  if (course_) {
    return course_->heightAt(x_m, y_m);
  }
  if (!rough_) {
    return 0.0;
  }
  const Heightfield& field = *rough_;
  // Bilinear interpolation on the grid centred at the origin.
  const int n = field.samples_per_side;
  const double half = 0.5 * (n - 1) * field.spacing_m;
  const double u = std::clamp((x_m + half) / field.spacing_m, 0.0, n - 1.001);
  const double v = std::clamp((y_m + half) / field.spacing_m, 0.0, n - 1.001);
  const int i = static_cast<int>(u);
  const int j = static_cast<int>(v);
  const double fu = u - i;
  const double fv = v - j;
  const auto h = [&](int a, int b) {
    return double(field.heights_m[static_cast<std::size_t>(b) * n + a]);
  };
  return (1 - fv) * ((1 - fu) * h(i, j) + fu * h(i + 1, j)) +
         fv * ((1 - fu) * h(i, j + 1) + fu * h(i + 1, j + 1));
}

std::pair<double, double> WorldGround::heightRange() const {
  if (course_) {
    return {course_->min_height_m, course_->max_height_m};
  }
  if (!rough_) {
    return {0.0, 0.0};
  }
  return {rough_->min_height_m, rough_->max_height_m};
}

void WorldGround::describe(SceneSnapshot& scene) const {
  scene.surface = surface_;
  if (course_) {
    const CourseGround& ground = *course_;
    scene.ground_columns = ground.columns;
    scene.ground_rows = ground.rows;
    scene.ground_spacing_m = ground.spacing_m;
    scene.ground_origin_m = {ground.origin_x_m, ground.origin_y_m};
    scene.ground_heights_m = ground.heights_m;
    for (const GroundPatch& patch : ground.patches) {
      scene.ground_patches.push_back(
          {patch.x_min_m, patch.x_max_m, patch.y_min_m, patch.y_max_m, patch.surface});
    }
  } else if (rough_) {
    const int n = rough_->samples_per_side;
    scene.ground_columns = n;
    scene.ground_rows = n;
    scene.ground_spacing_m = rough_->spacing_m;
    const double half = 0.5 * (n - 1) * rough_->spacing_m;
    scene.ground_origin_m = {-half, -half};
    scene.ground_heights_m = std::shared_ptr<const std::vector<float>>(rough_, &rough_->heights_m);
  }
}

}  // namespace dyret
