#include "engine/evo/evaluation_order.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dyret {

namespace {

double chebyshev(const Morphology& a, const Morphology& b) {
  double d = 0.0;
  for (Leg leg : kAllLegs) {
    d = std::max({d, std::abs(a.leg(leg).femur_mm - b.leg(leg).femur_mm),
                  std::abs(a.leg(leg).tibia_mm - b.leg(leg).tibia_mm)});
  }
  return d;
}

}  // namespace

std::vector<int> morphologyOrder(const std::vector<Morphology>& morphologies,
                                 const Morphology& start, bool reversed) {
  std::vector<int> order;
  std::vector<bool> used(morphologies.size(), false);
  Morphology current = start;
  for (std::size_t step = 0; step < morphologies.size(); ++step) {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < morphologies.size(); ++i) {
      if (!used[i]) {
        const double d = chebyshev(current, morphologies[i]);
        if (d < best_distance) {  // strictly nearer: ties keep the earlier individual
          best_distance = d;
          best = static_cast<int>(i);
        }
      }
    }
    used[best] = true;
    order.push_back(best);
    current = morphologies[best];
  }
  if (reversed) {
    std::reverse(order.begin(), order.end());
  }
  return order;
}

}  // namespace dyret
