#include "engine/evo/objectives_space.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "engine/core/demand.h"

namespace dyret {

std::vector<double> toMaximised(const std::vector<double>& values,
                                const std::vector<ObjectiveSpec>& specs) {
  DYRET_DEMAND(values.size() == specs.size());
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[i] = specs[i].maximise ? values[i] : -values[i];
  }
  return out;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < b[i]) {
      return false;
    }
    better |= a[i] > b[i];
  }
  return better;
}

std::vector<std::vector<int>> nonDominatedFronts(const std::vector<std::vector<double>>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> dominated(n);
  std::vector<int> count(n, 0);
  std::vector<std::vector<int>> fronts(1);
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) {
      if (p == q) {
        continue;
      }
      if (dominates(points[p], points[q])) {
        dominated[p].push_back(q);
      } else if (dominates(points[q], points[p])) {
        ++count[p];
      }
    }
    if (count[p] == 0) {
      fronts[0].push_back(p);
    }
  }
  for (std::size_t f = 0; !fronts[f].empty(); ++f) {
    std::vector<int> next;
    for (int p : fronts[f]) {
      for (int q : dominated[p]) {
        if (--count[q] == 0) {
          next.push_back(q);
        }
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(next);
  }
  fronts.pop_back();
  return fronts;
}

std::vector<double> crowdingDistances(const std::vector<std::vector<double>>& points,
                                      const std::vector<int>& front) {
  const std::size_t m = front.size();
  std::vector<double> distance(m, 0.0);
  if (m == 0) {
    return distance;
  }
  const std::size_t objectives = points[front[0]].size();
  std::vector<std::size_t> order(m);
  for (std::size_t k = 0; k < objectives; ++k) {
    std::iota(order.begin(), order.end(), 0);
    // Stable, index-ordered ties keep the result independent of the input order's accidents.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return points[front[a]][k] < points[front[b]][k];
    });
    const double lo = points[front[order.front()]][k];
    const double hi = points[front[order.back()]][k];
    distance[order.front()] = std::numeric_limits<double>::infinity();
    distance[order.back()] = std::numeric_limits<double>::infinity();
    if (hi - lo <= 0.0) {
      continue;
    }
    for (std::size_t i = 1; i + 1 < m; ++i) {
      distance[order[i]] +=
          (points[front[order[i + 1]]][k] - points[front[order[i - 1]]][k]) / (hi - lo);
    }
  }
  return distance;
}

namespace {

/// Area dominated by 2-D maximised points above the reference.
double hypervolume2d(std::vector<std::pair<double, double>> pts, double rx, double ry) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second > b.second);
  });
  double area = 0.0;
  double best_y = ry;
  for (const auto& [x, y] : pts) {
    if (y > best_y) {
      area += (x - rx) * (y - best_y);
      best_y = y;
    }
  }
  return area;
}

}  // namespace

double hypervolume(const std::vector<std::vector<double>>& points,
                   const std::vector<double>& reference) {
  const std::size_t d = reference.size();
  DYRET_DEMAND(d >= 1 && d <= 3);
  std::vector<std::vector<double>> kept;
  for (const auto& p : points) {
    DYRET_DEMAND(p.size() == d);
    bool above = true;
    for (std::size_t i = 0; i < d; ++i) {
      above &= p[i] > reference[i];
    }
    if (above) {
      kept.push_back(p);
    }
  }
  if (kept.empty()) {
    return 0.0;
  }
  if (d == 1) {
    double best = reference[0];
    for (const auto& p : kept) {
      best = std::max(best, p[0]);
    }
    return best - reference[0];
  }
  if (d == 2) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : kept) {
      pts.emplace_back(p[0], p[1]);
    }
    return hypervolume2d(pts, reference[0], reference[1]);
  }
  // 3-D: sweep down the third objective; between consecutive levels the slice is the 2-D
  // hypervolume of every point at or above the upper level.
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a[2] > b[2]; });
  double volume = 0.0;
  std::vector<std::pair<double, double>> slice;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    slice.emplace_back(kept[i][0], kept[i][1]);
    const double lower = i + 1 < kept.size() ? kept[i + 1][2] : reference[2];
    const double height = kept[i][2] - lower;
    if (height > 0.0) {
      volume += height * hypervolume2d(slice, reference[0], reference[1]);
    }
  }
  return volume;
}

}  // namespace dyret
