#include "engine/sim/course_ground.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dyret {
namespace {

Course flatThenGravel() {
  Course course;
  course.strips = {{*findSurfacePreset("lab-carpet"), 1.0}, {*findSurfacePreset("gravel"), 6.0}};
  return course;
}

TEST(CourseGround, PatchesCoverTheWindowWithTheCoursesSurfaces) {
  const auto ground = makeCourseGround(flatThenGravel(), 0.0, 7);
  ASSERT_EQ(ground->patches.size(), 2U);
  EXPECT_EQ(ground->patchAt(0.0, 0.5).surface.name, "lab-carpet");
  EXPECT_EQ(ground->patchAt(0.0, 1.5).surface.name, "gravel");
  EXPECT_NEAR(ground->patches[0].y_max_m, 1.0, 0.5 * ground->spacing_m);
  EXPECT_NEAR(ground->origin_y_m + (ground->rows - 1) * ground->spacing_m, 4.5, ground->spacing_m);
  // Flat where the carpet is, bumps of about the gravel's size beyond the transition.
  EXPECT_EQ(ground->heightAt(0.3, 0.2), 0.0);
  double sum_sq = 0.0;
  int n = 0;
  for (double y = 1.5; y < 4.0; y += 0.01) {
    for (double x = -1.5; x < 1.5; x += 0.05) {
      const double h = ground->heightAt(x, y);
      sum_sq += h * h;
      ++n;
    }
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_NEAR(rms, findSurfacePreset("gravel")->roughness_rms_m, 0.004);
}

TEST(CourseGround, RoughGroundFlattensTowardsAChangeOfSurface) {
  const auto ground = makeCourseGround(flatThenGravel(), 0.0, 7);
  double worst_near = 0.0;
  for (double x = -1.5; x < 1.5; x += 0.01) {
    worst_near = std::max(worst_near, std::abs(ground->heightAt(x, 1.0)));
    // Within the 0.1 m transition the bumps stay within their share of it.
    EXPECT_LE(std::abs(ground->heightAt(x, 1.02)), 0.25 * 0.06 + 1e-6) << x;
  }
  EXPECT_LT(worst_near, 1e-6);
}

TEST(CourseGround, GroundsAtTwoPlacesAgreeWhereTheyOverlap) {
  const Course course = flatThenGravel();
  const auto here = makeCourseGround(course, 0.0, 3);
  const auto further = makeCourseGround(course, 2.0, 3);
  const auto other_seed = makeCourseGround(course, 0.0, 4);
  double differs = 0.0;
  for (double y = 1.5; y < 4.0; y += 0.137) {
    for (double x = -1.0; x < 1.0; x += 0.111) {
      EXPECT_NEAR(here->heightAt(x, y), further->heightAt(x, y - 2.0), 1e-6) << x << " " << y;
      differs = std::max(differs, std::abs(here->heightAt(x, y) - other_seed->heightAt(x, y)));
    }
  }
  EXPECT_GT(differs, 0.005);  // another seed, other bumps
}

TEST(CourseGround, ABoxSplitsTheStripsIntoPatches) {
  Course course = flatThenGravel();
  course.boxes = {{*findSurfacePreset("ice"), -0.5, 0.5, 0.2, 0.6}};
  const auto ground = makeCourseGround(course, 0.0, 1);
  EXPECT_EQ(ground->patchAt(0.0, 0.4).surface.name, "ice");
  EXPECT_EQ(ground->patchAt(0.7, 0.4).surface.name, "lab-carpet");
  EXPECT_EQ(ground->patchAt(0.0, 0.8).surface.name, "lab-carpet");
  double area = 0.0;
  for (const GroundPatch& p : ground->patches) {
    area += (p.x_max_m - p.x_min_m) * (p.y_max_m - p.y_min_m);
  }
  const double width = (ground->columns - 1) * ground->spacing_m;
  const double length = (ground->rows - 1) * ground->spacing_m;
  EXPECT_NEAR(area, width * length, 1e-9);  // no gaps, no overlaps
}

}  // namespace
}  // namespace dyret
