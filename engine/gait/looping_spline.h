// engine/gait: foot paths (looping centripetal Catmull-Rom splines sampled by arc length), the
// high-level and variable-complexity gait controllers, wag, leg phases and the complexity map.
// Depends on core/, model/ (morphology) and Eigen.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dyret {

/// A closed cubic Hermite spline through N control points with centripetal Catmull-Rom tangents
/// (alpha = 0.5), parameterised by t in [0, N) with knots rescaled so the last one is N, and
/// sampled by arc length. Segment i runs from point i to point (i + 1) mod N.
class LoopingSpline {
 public:
  /// @param points at least 3 control points (mm); coincident neighbours are allowed (the
  /// segment between them is then a point).
  explicit LoopingSpline(std::vector<Eigen::Vector3d> points, double alpha = 0.5);

  int pointCount() const { return static_cast<int>(points_.size()); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// N + 1 knots: 0 = t_0 < t_1 < ... < t_N = N.
  const std::vector<double>& knots() const { return knots_; }

  /// Position at parameter t (taken modulo N).
  Eigen::Vector3d positionAtParameter(double t) const;
  /// d position / d t.
  Eigen::Vector3d derivativeAtParameter(double t) const;

  double totalLength() const { return total_length_; }
  double segmentLength(int segment) const;

  /// Parameter whose arc length from point 0 is s (s taken modulo the total length).
  double parameterAtArcLength(double s) const;
  Eigen::Vector3d positionAtArcLength(double s) const {
    return positionAtParameter(parameterAtArcLength(s));
  }

 private:
  struct Segment {
    Eigen::Vector3d p0, m0, p1, m1;  ///< end points and tangents scaled by the knot interval
    double t0{0.0}, dt{1.0};
    std::vector<double> cumulative;  ///< arc length at each sub-interval boundary
  };
  static constexpr int kSubIntervals = 32;

  Eigen::Vector3d segmentPosition(const Segment& segment, double u) const;
  Eigen::Vector3d segmentDerivative(const Segment& segment, double u) const;  ///< d/du
  double segmentArcLength(const Segment& segment, double u0, double u1) const;
  int segmentAt(double t) const;

  std::vector<Eigen::Vector3d> points_;
  std::vector<double> knots_;
  std::vector<Segment> segments_;
  std::vector<double> segment_start_length_;
  double total_length_{0.0};
};

}  // namespace dyret
