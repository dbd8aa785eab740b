#pragma once

#include <filesystem>
#include <string>

#include "engine/sim/course.h"

namespace dyret {

inline constexpr const char* kCourseFormatVersion = "dyret-course/1";

/// Reads a course file:
///   format: dyret-course/1
///   name: mixed-three
///   transition_m: 0.1            # optional (0.1): rough ground flattens towards a change, 0..2
///   strips:                      # along the walking direction from the start, at least one
///     - {surface: concrete, length_m: 4}   # a preset or a surface file (relative to this file)
///     - {surface: sand, length_m: 4}       # length 0.1..1000 m
///   boxes:                       # optional, on top of the strips, the later over the earlier
///     - {surface: grass, x_m: [-0.5, 0.5], y_m: [2, 3]}   # across, along (m), min < max
/// @param directory where a surface file named in the course is looked for
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
Course parseCourseFile(const std::string& text, const std::string& source,
                       const std::filesystem::path& directory);
Course loadCourseFile(const std::filesystem::path& path);

/// A bundled course by name (resources/courses/<name>.yaml) or the path of a course file.
/// @throws ConfigError naming the option and the courses there are.
Course resolveCourse(const std::string& name_or_path, const std::string& option_name = "COURSE");

/// The names of the bundled courses.
std::vector<std::string> bundledCourseNames();

}  // namespace dyret
