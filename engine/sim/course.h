#pragma once

#include <string>
#include <vector>

#include "engine/sim/surface.h"

namespace dyret {

/// A stretch of one surface across the whole course, `length_m` long in the walking direction.
struct CourseStrip {
  Surface surface;
  double length_m{1.0};
};

/// A rectangle of one surface laid over the strips (course frame, m).
struct CourseBox {
  Surface surface;
  double x_min_m{0.0}, x_max_m{0.0};
  double y_min_m{0.0}, y_max_m{0.0};
};

/// A terrain course in its own frame: the strips are laid one after another along +y from
/// y = 0 (the robot's start), the first reaching back behind the start and the last on past the
/// end; boxes lie on top, the later over the earlier. Across (x) the strips have no edge.
struct Course {
  std::string name;
  std::vector<CourseStrip> strips;
  std::vector<CourseBox> boxes;
  /// Rough ground flattens towards a change of surface over this distance, so a walk from one
  /// strip onto the next meets no step (m).
  double transition_m{0.1};

  /// Where the last strip begins to end: the distance a walk along the course covers.
  double lengthM() const;
  /// The surface under (x, y) of the course frame.
  const Surface& surfaceAt(double x_m, double y_m) const;
  /// The distinct surfaces of the course, in order of first appearance.
  std::vector<Surface> surfaces() const;
};

}  // namespace dyret
