#include "engine/gait/looping_spline.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/demand.h"

namespace dyret {

namespace {

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussNodes = {0.0, -0.5384693101056831, 0.5384693101056831,
                                               -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.5688888888888889, 0.4786286704993665,
                                                 0.4786286704993665, 0.2369268850561891,
                                                 0.2369268850561891};

double positiveModulo(double value, double period) {
  double r = std::fmod(value, period);
  if (r < 0.0) {
    r += period;
  }
  return r >= period ? 0.0 : r;
}

}  // namespace

LoopingSpline::LoopingSpline(std::vector<Eigen::Vector3d> points, double alpha)
    : points_(std::move(points)) {
  DYRET_DEMAND(points_.size() >= 3);
  const int n = pointCount();

  // Knots from centripetal distances, the wrap segment included, rescaled so t_N = N. A tiny
  // floor keeps coincident points from producing a zero interval.
  knots_.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    const double distance = (points_[(i + 1) % n] - points_[i]).norm();
    knots_[i + 1] = knots_[i] + std::max(std::pow(distance, alpha), 1e-6);
  }
  const double scale = n / knots_[n];
  for (double& knot : knots_) {
    knot *= scale;
  }
  knots_[n] = n;

  // Knot at any integer index, wrapping by +-N.
  const auto knot = [&](int i) {
    const int wraps = (i >= 0) ? i / n : -((-i + n - 1) / n);
    return knots_[i - wraps * n] + wraps * n;
  };
  const auto point = [&](int i) { return points_[((i % n) + n) % n]; };

  // Tangent of the non-uniform Catmull-Rom interpolant at each point.
  std::vector<Eigen::Vector3d> tangents(n);
  for (int i = 0; i < n; ++i) {
    const double tm = knot(i - 1);
    const double t = knot(i);
    const double tp = knot(i + 1);
    tangents[i] = point(i - 1) * (t - tp) / ((tp - tm) * (t - tm)) +
                  point(i + 1) * (t - tm) / ((tp - tm) * (tp - t)) -
                  point(i) * ((t - tm) - (tp - t)) / ((tp - t) * (t - tm));
  }

  // Segments with arc-length tables (5-point Gauss-Legendre on 32 sub-intervals each).
  segments_.resize(n);
  segment_start_length_.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    Segment& seg = segments_[i];
    seg.t0 = knots_[i];
    seg.dt = knots_[i + 1] - knots_[i];
    seg.p0 = points_[i];
    seg.p1 = points_[(i + 1) % n];
    seg.m0 = tangents[i] * seg.dt;
    seg.m1 = tangents[(i + 1) % n] * seg.dt;
    seg.cumulative.assign(kSubIntervals + 1, 0.0);
    for (int k = 0; k < kSubIntervals; ++k) {
      seg.cumulative[k + 1] = seg.cumulative[k] + segmentArcLength(seg, double(k) / kSubIntervals,
                                                                   double(k + 1) / kSubIntervals);
    }
    segment_start_length_[i + 1] = segment_start_length_[i] + seg.cumulative.back();
  }
  total_length_ = segment_start_length_[n];
}

Eigen::Vector3d LoopingSpline::segmentPosition(const Segment& s, double u) const {
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1;
  const double h10 = u3 - 2 * u2 + u;
  const double h01 = -2 * u3 + 3 * u2;
  const double h11 = u3 - u2;
  return h00 * s.p0 + h10 * s.m0 + h01 * s.p1 + h11 * s.m1;
}

Eigen::Vector3d LoopingSpline::segmentDerivative(const Segment& s, double u) const {
  const double u2 = u * u;
  const double d00 = 6 * u2 - 6 * u;
  const double d10 = 3 * u2 - 4 * u + 1;
  const double d01 = -6 * u2 + 6 * u;
  const double d11 = 3 * u2 - 2 * u;
  return d00 * s.p0 + d10 * s.m0 + d01 * s.p1 + d11 * s.m1;
}

double LoopingSpline::segmentArcLength(const Segment& s, double u0, double u1) const {
  const double half = 0.5 * (u1 - u0);
  const double mid = 0.5 * (u1 + u0);
  double sum = 0.0;
  for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
    sum += kGaussWeights[k] * segmentDerivative(s, mid + half * kGaussNodes[k]).norm();
  }
  return sum * half;
}

int LoopingSpline::segmentAt(double t) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  return std::clamp(static_cast<int>(it - knots_.begin()) - 1, 0, pointCount() - 1);
}

Eigen::Vector3d LoopingSpline::positionAtParameter(double t) const {
  t = positiveModulo(t, pointCount());
  const Segment& seg = segments_[segmentAt(t)];
  return segmentPosition(seg, std::clamp((t - seg.t0) / seg.dt, 0.0, 1.0));
}

Eigen::Vector3d LoopingSpline::derivativeAtParameter(double t) const {
  t = positiveModulo(t, pointCount());
  const Segment& seg = segments_[segmentAt(t)];
  return segmentDerivative(seg, std::clamp((t - seg.t0) / seg.dt, 0.0, 1.0)) / seg.dt;
}

double LoopingSpline::segmentLength(int segment) const {
  return segments_.at(segment).cumulative.back();
}

double LoopingSpline::parameterAtArcLength(double s) const {
  if (total_length_ <= 0.0) {
    return 0.0;
  }
  s = positiveModulo(s, total_length_);
  // Segment, then sub-interval, by binary search on the tables.
  const auto seg_it =
      std::upper_bound(segment_start_length_.begin(), segment_start_length_.end(), s);
  const int i =
      std::clamp(static_cast<int>(seg_it - segment_start_length_.begin()) - 1, 0, pointCount() - 1);
  const Segment& seg = segments_[i];
  const double local = s - segment_start_length_[i];
  const auto sub_it = std::upper_bound(seg.cumulative.begin(), seg.cumulative.end(), local);
  const int k =
      std::clamp(static_cast<int>(sub_it - seg.cumulative.begin()) - 1, 0, kSubIntervals - 1);
  double lo = double(k) / kSubIntervals;
  double hi = double(k + 1) / kSubIntervals;
  const double target = local - seg.cumulative[k];
  const double u_start = lo;

  // Newton on the arc length within the sub-interval, safeguarded by bisection.
  const double span = seg.cumulative[k + 1] - seg.cumulative[k];
  double u = span > 0.0 ? lo + (hi - lo) * std::clamp(target / span, 0.0, 1.0) : lo;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double error = segmentArcLength(seg, u_start, u) - target;
    if (std::abs(error) < 1e-10) {
      break;
    }
    if (error > 0.0) {
      hi = u;
    } else {
      lo = u;
    }
    const double speed = segmentDerivative(seg, u).norm();
    double next = speed > 1e-12 ? u - error / speed : 0.5 * (lo + hi);
    if (next <= lo || next >= hi) {
      next = 0.5 * (lo + hi);
    }
    u = next;
  }
  return seg.t0 + u * seg.dt;
}

}  // namespace dyret
