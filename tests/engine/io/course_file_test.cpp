#include "engine/io/course_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const std::string kGood =
    "format: dyret-course/1\n"
    "name: three\n"
    "strips:\n"
    "  - {surface: concrete, length_m: 2}\n"
    "  - {surface: sand, length_m: 3}\n"
    "boxes:\n"
    "  - {surface: gravel, x_m: [-0.5, 0.5], y_m: [1, 1.5]}\n";

TEST(CourseFile, ReadsStripsAndBoxes) {
  const Course course = parseCourseFile(kGood, "c.yaml", ".");
  EXPECT_EQ(course.name, "three");
  ASSERT_EQ(course.strips.size(), 2U);
  EXPECT_EQ(course.strips[1].surface.name, "sand");
  EXPECT_DOUBLE_EQ(course.strips[1].length_m, 3.0);
  ASSERT_EQ(course.boxes.size(), 1U);
  EXPECT_EQ(course.boxes[0].surface.name, "gravel");
  EXPECT_DOUBLE_EQ(course.boxes[0].y_max_m, 1.5);
  EXPECT_DOUBLE_EQ(course.transition_m, 0.1);
  EXPECT_DOUBLE_EQ(course.lengthM(), 5.0);
}

TEST(CourseFile, BadFilesNameTheLineAndKey) {
  const std::string head = "format: dyret-course/1\nname: c\n";
  const struct {
    std::string text;
    std::string expected;
  } cases[] = {
      {"", "c.yaml: the file is empty"},
      {"format: dyret-course/2\n", "c.yaml:1: format: unknown format version"},
      {head, "c.yaml:1: strips: missing"},
      {head + "strips: []\n", "c.yaml:3: strips: a list of 1 to 100 strips"},
      {head + "strips:\n  - {surface: lava, length_m: 2}\n",
       "c.yaml:4: strips.surface: 'lava' is neither a surface"},
      {head + "strips:\n  - {surface: sand, length_m: 0}\n",
       "c.yaml:4: strips.length_m: 0 is outside [0.1, 1000] m"},
      {head + "strips:\n  - {surface: sand, length_m: 1, colour: red}\n",
       "c.yaml:4: strips.colour: unknown key"},
      {head + "strips:\n  - {surface: sand, length_m: 1}\nboxes:\n"
              "  - {surface: sand, x_m: [1, 0], y_m: [0, 1]}\n",
       "c.yaml:6: boxes.x_m: two numbers [min, max], min < max"},
      {head + "strips:\n  - {surface: sand, length_m: 1}\nboxes:\n"
              "  - {surface: sand, x_m: [0, 1]}\n",
       "c.yaml:6: boxes.y_m: missing"},
      {head + "transition_m: -1\nstrips:\n  - {surface: sand, length_m: 1}\n",
       "c.yaml:3: transition_m: -1 is outside [0, 2] m"},
      {"format: dyret-course/1\nname: ../up\nstrips:\n  - {surface: sand, length_m: 1}\n",
       "c.yaml:2: name: a name of its own"},
  };
  for (const auto& c : cases) {
    try {
      parseCourseFile(c.text, "c.yaml", ".");
      ADD_FAILURE() << c.expected;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.expected, 0), 0U) << e.what();
    }
  }
}

TEST(CourseFile, ASurfaceFileIsFoundBesideTheCourse) {
  const auto dir = test::scratchDir("course-file-surface");
  std::ofstream(dir / "mud.yaml") << "format: dyret-surface/1\nname: mud\nfriction: 0.4\n"
                                     "contact_stiffness_n_per_m: 3000\n"
                                     "contact_damping_n_s_per_m: 900\n";
  std::ofstream(dir / "muddy.yaml") << "format: dyret-course/1\nname: muddy\nstrips:\n"
                                       "  - {surface: mud.yaml, length_m: 2}\n";
  const Course course = loadCourseFile(dir / "muddy.yaml");
  EXPECT_EQ(course.strips[0].surface.name, "mud");
  EXPECT_DOUBLE_EQ(course.strips[0].surface.friction, 0.4);
}

TEST(CourseFile, BundledCoursesLoadByName) {
  const std::vector<std::string> names = bundledCourseNames();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    EXPECT_EQ(resolveCourse(name).name, name);
  }
  try {
    resolveCourse("moon", "--course");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--course: 'moon' is neither a bundled course (mixed"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dyret
