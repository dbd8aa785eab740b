#include "engine/sim/course.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

Course threeStrips() {
  Course course;
  course.strips = {{*findSurfacePreset("concrete"), 2.0},
                   {*findSurfacePreset("sand"), 3.0},
                   {*findSurfacePreset("gravel"), 1.0}};
  course.boxes = {{*findSurfacePreset("ice"), -0.5, 0.5, 1.0, 1.5},
                  {*findSurfacePreset("sand"), 0.0, 0.2, 1.2, 1.3}};
  return course;
}

TEST(Course, StripsFollowEachOtherAndTheEndsReachOn) {
  const Course course = threeStrips();
  EXPECT_DOUBLE_EQ(course.lengthM(), 6.0);
  EXPECT_EQ(course.surfaceAt(3.0, -10.0).name, "concrete");  // behind the start
  EXPECT_EQ(course.surfaceAt(0.0, 1.99).name, "concrete");
  EXPECT_EQ(course.surfaceAt(0.0, 2.0).name, "sand");
  EXPECT_EQ(course.surfaceAt(0.0, 5.5).name, "gravel");
  EXPECT_EQ(course.surfaceAt(-7.0, 50.0).name, "gravel");  // past the end, and far across
}

TEST(Course, BoxesLieOnTopTheLaterOverTheEarlier) {
  const Course course = threeStrips();
  EXPECT_EQ(course.surfaceAt(0.4, 1.1).name, "ice");
  EXPECT_EQ(course.surfaceAt(0.1, 1.25).name, "sand");  // the second box, over the first
  EXPECT_EQ(course.surfaceAt(0.6, 1.1).name, "concrete");
}

TEST(Course, ListsItsSurfacesOnce) {
  const std::vector<Surface> surfaces = threeStrips().surfaces();
  ASSERT_EQ(surfaces.size(), 4U);
  EXPECT_EQ(surfaces[0].name, "concrete");
  EXPECT_EQ(surfaces[3].name, "ice");
}

}  // namespace
}  // namespace dyret
