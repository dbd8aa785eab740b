#include "engine/gait/complexity_map.h"

#include <algorithm>

namespace dyret {

ComplexityWindow complexityWindow(const ComplexityRange& range, double complexity) {
  const double c = std::clamp(complexity, 0.0, 1.0);
  const double width = range.min_range + c * ((range.max - range.min) - range.min_range);
  ComplexityWindow window{range.centre - width / 2, range.centre + width / 2};
  if (window.hi > range.max) {
    window.lo -= window.hi - range.max;
    window.hi = range.max;
  }
  if (window.lo < range.min) {
    window.hi += range.min - window.lo;
    window.lo = range.min;
  }
  return window;
}

double decodeWithComplexity(const ComplexityRange& range, double complexity, double gene) {
  const ComplexityWindow window = complexityWindow(range, complexity);
  return window.lo + std::clamp(gene, 0.0, 1.0) * (window.hi - window.lo);
}

}  // namespace dyret
