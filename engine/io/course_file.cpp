#include "engine/io/course_file.h"

#include <algorithm>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"
#include "engine/io/surface_file.h"

namespace dyret {

namespace {

using io_detail::MapReader;

Surface readSurface(MapReader& map, const std::filesystem::path& directory) {
  const std::string name = map.string("surface");
  if (const auto preset = findSurfacePreset(name)) {
    return *preset;
  }
  const std::filesystem::path file = directory / name;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    map.fail("surface", "'" + excerpt(name) + "' is neither a surface (" + surfacePresetNames() +
                            ") nor a surface file beside the course");
  }
  return loadSurfaceFile(file);
}

/// A [min, max] pair with min < max inside ±limit.
std::pair<double, double> readRange(MapReader& map, const std::string& key, double limit) {
  const std::vector<double> values =
      io_detail::readNumberList(map.require(key), map.childPath(key), map.source());
  if (values.size() != 2 || !(values[0] < values[1]) || values[0] < -limit || values[1] > limit) {
    map.fail(key, "two numbers [min, max], min < max, within ±" + formatNumber(limit) + " m");
  }
  return {values[0], values[1]};
}

}  // namespace

Course parseCourseFile(const std::string& text, const std::string& source,
                       const std::filesystem::path& directory) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  MapReader map(document, "", source);
  map.allowOnly({"format", "name", "transition_m", "strips", "boxes"});
  const std::string format = map.string("format");
  if (format != kCourseFormatVersion) {
    map.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                           kCourseFormatVersion + ")");
  }
  Course course;
  course.name = map.string("name");
  if (!isFileName(course.name)) {
    map.fail("name", "a name of its own: letters, digits, '.', '-', '+' or '_'");
  }
  course.transition_m = map.optionalNumber("transition_m").value_or(0.1);
  if (course.transition_m < 0.0 || course.transition_m > 2.0) {
    map.fail("transition_m", formatNumber(course.transition_m) + " is outside [0, 2] m");
  }
  const YAML::Node strips = map.require("strips");
  if (!strips.IsSequence() || strips.size() == 0 || strips.size() > 100) {
    map.fail("strips", "a list of 1 to 100 strips {surface, length_m}");
  }
  for (const auto& entry : strips) {
    MapReader s(entry, "strips", source);
    s.allowOnly({"surface", "length_m"});
    CourseStrip strip;
    strip.surface = readSurface(s, directory);
    strip.length_m = s.number("length_m");
    if (!(strip.length_m >= 0.1 && strip.length_m <= 1000.0)) {
      s.fail("length_m", formatNumber(strip.length_m) + " is outside [0.1, 1000] m");
    }
    s.finish();
    course.strips.push_back(strip);
  }
  const YAML::Node boxes = map.optional("boxes");
  if (boxes.IsDefined() && !boxes.IsNull()) {
    if (!boxes.IsSequence() || boxes.size() > 1000) {
      map.fail("boxes", "a list of at most 1000 boxes {surface, x_m, y_m}");
    }
    for (const auto& entry : boxes) {
      MapReader b(entry, "boxes", source);
      b.allowOnly({"surface", "x_m", "y_m"});
      CourseBox box;
      box.surface = readSurface(b, directory);
      std::tie(box.x_min_m, box.x_max_m) = readRange(b, "x_m", 100.0);
      std::tie(box.y_min_m, box.y_max_m) = readRange(b, "y_m", 2000.0);
      b.finish();
      course.boxes.push_back(box);
    }
  }
  map.finish();
  return course;
}

Course loadCourseFile(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseCourseFile(*text, path.string(), path.parent_path());
}

std::vector<std::string> bundledCourseNames() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(resourceDir() / "courses", error)) {
    if (entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

Course resolveCourse(const std::string& name_or_path, const std::string& option_name) {
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_path, error)) {
    return loadCourseFile(name_or_path);
  }
  const std::filesystem::path bundled = resourceDir() / "courses" / (name_or_path + ".yaml");
  if (isFileName(name_or_path) && std::filesystem::is_regular_file(bundled, error)) {
    return loadCourseFile(bundled);
  }
  std::string names;
  for (const std::string& name : bundledCourseNames()) {
    names += (names.empty() ? "" : ", ") + name;
  }
  throw ConfigError(option_name + ": '" + excerpt(name_or_path) +
                    "' is neither a bundled course (" + names + ") nor a course file");
}

}  // namespace dyret
