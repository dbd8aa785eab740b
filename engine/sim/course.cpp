#include "engine/sim/course.h"

#include <algorithm>

namespace dyret {

double Course::lengthM() const {
  double length = 0.0;
  for (const CourseStrip& strip : strips) {
    length += strip.length_m;
  }
  return length;
}

const Surface& Course::surfaceAt(double x_m, double y_m) const {
  for (auto box = boxes.rbegin(); box != boxes.rend(); ++box) {
    if (x_m >= box->x_min_m && x_m < box->x_max_m && y_m >= box->y_min_m && y_m < box->y_max_m) {
      return box->surface;
    }
  }
  double end = 0.0;
  for (std::size_t i = 0; i + 1 < strips.size(); ++i) {
    end += strips[i].length_m;
    if (y_m < end) {
      return strips[i].surface;
    }
  }
  return strips.back().surface;
}

std::vector<Surface> Course::surfaces() const {
  std::vector<Surface> found;
  const auto note = [&](const Surface& s) {
    if (std::none_of(found.begin(), found.end(), [&](const Surface& f) { return f == s; })) {
      found.push_back(s);
    }
  };
  for (const CourseStrip& strip : strips) {
    note(strip.surface);
  }
  for (const CourseBox& box : boxes) {
    note(box.surface);
  }
  return found;
}

}  // namespace dyret
