#include "engine/terrain/plane_fit_roughness.h"

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

namespace dyret {

namespace {

/// A plane n·p + d = 0 with |n| = 1.
struct Plane {
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
  double offset{0.0};
  double distance(const Eigen::Vector3d& p) const { return std::abs(normal.dot(p) + offset); }
};

/// The plane through three points, or nothing when they are (nearly) on one line.
bool planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  Plane& plane) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  if (length < 1e-12) {
    return false;
  }
  plane.normal = n / length;
  plane.offset = -plane.normal.dot(a);
  return true;
}

/// The least-squares plane of the points: through their centroid, normal along the smallest
/// principal axis.
Plane leastSquaresPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    centroid += p;
  }
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    scatter += (p - centroid) * (p - centroid).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Plane plane;
  plane.normal = solver.eigenvectors().col(0).normalized();  // eigenvalues ascending
  plane.offset = -plane.normal.dot(centroid);
  return plane;
}

}  // namespace

RoughnessFeatures planeFitRoughness(const std::vector<Eigen::Vector3d>& camera_points,
                                    const PlaneFitOptions& options) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(camera_points.size());
  for (const auto& p : camera_points) {
    if (p.z() > 0.001 && p.z() < 10000.0 && p.allFinite()) {
      points.push_back(p);
    }
  }
  RoughnessFeatures features;
  if (points.size() < 3 || static_cast<int>(points.size()) < options.min_inliers) {
    return features;
  }
  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  std::vector<std::size_t> best;
  std::vector<std::size_t> inliers;
  // As PCL: the draws needed for `probability` of one all-inlier sample, from the best
  // sample's inlier fraction so far.
  double needed = options.max_iterations;
  for (int i = 0; i < options.max_iterations && i < needed; ++i) {
    Plane candidate;
    if (!planeThrough(points[pick(random)], points[pick(random)], points[pick(random)],
                      candidate)) {
      continue;
    }
    inliers.clear();
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (candidate.distance(points[k]) <= options.distance_threshold_m) {
        inliers.push_back(k);
      }
    }
    if (inliers.size() > best.size()) {
      best.swap(inliers);
      const double w = static_cast<double>(best.size()) / static_cast<double>(points.size());
      const double all_inliers = w * w * w;
      needed = all_inliers >= 1.0 ? 1.0
                                  : std::log(1.0 - options.probability) /
                                        std::log(std::max(1e-12, 1.0 - all_inliers));
    }
  }
  if (static_cast<int>(best.size()) < options.min_inliers) {
    return features;  // the robot publishes zeros
  }
  std::vector<Eigen::Vector3d> support;
  support.reserve(best.size());
  for (std::size_t k : best) {
    support.push_back(points[k]);
  }
  const Plane plane = leastSquaresPlane(support);
  double sum = 0.0;
  double sum_squares = 0.0;
  for (const auto& p : support) {
    const double d_mm = 1000.0 * plane.distance(p);
    sum += d_mm;
    sum_squares += d_mm * d_mm;
  }
  const double n = static_cast<double>(support.size());
  features.inliers = static_cast<int>(support.size());
  features.mean_mm = sum / n;
  features.mse_mm2 = sum_squares / n;
  features.sd_mm = std::sqrt(std::max(0.0, features.mse_mm2 - features.mean_mm * features.mean_mm));
  return features;
}

}  // namespace dyret
