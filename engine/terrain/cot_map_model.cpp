#include "engine/terrain/cot_map_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "engine/core/demand.h"

namespace dyret {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The polynomial's terms for standardised features.
Eigen::VectorXd terms2d(double r, double h) {
  Eigen::VectorXd x(6);
  x << 1.0, r, h, r * r, r * h, h * h;
  return x;
}

Eigen::VectorXd terms1d(double r) {
  Eigen::VectorXd x(3);
  x << 1.0, r, r * r;
  return x;
}

double meanOf(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

/// A scale that makes the values' spread about 1 (1 when they do not spread).
double scaleOf(const std::vector<double>& v, double mean) {
  double sum = 0.0;
  for (double x : v) {
    sum += (x - mean) * (x - mean);
  }
  const double sd = v.size() > 1 ? std::sqrt(sum / static_cast<double>(v.size() - 1)) : 0.0;
  return sd > 1e-12 ? sd : 1.0;
}

}  // namespace

void CellCotModel::add(const CotSample& sample) {
  DYRET_DEMAND(std::isfinite(sample.roughness) && std::isfinite(sample.hardness) &&
               std::isfinite(sample.cot));
  samples_.push_back(sample);
  refit();
}

void CellCotModel::refit() {
  std::vector<double> r, h;
  for (const CotSample& s : samples_) {
    r.push_back(s.roughness);
    if (s.hardness != 0.0) {
      h.push_back(s.hardness);
    }
  }
  r_mean_ = meanOf(r);
  r_scale_ = scaleOf(r, r_mean_);
  r_min_ = *std::min_element(r.begin(), r.end());
  r_max_ = *std::max_element(r.begin(), r.end());
  with_hardness_ = static_cast<int>(h.size());
  if (!h.empty()) {
    h_mean_ = meanOf(h);
    h_scale_ = scaleOf(h, h_mean_);
    h_min_ = *std::min_element(h.begin(), h.end());
    h_max_ = *std::max_element(h.begin(), h.end());
  }
  // Least squares with a tiny ridge: a cell with few walks still gets the smallest-norm fit;
  // its uncertainty is infinite until there are more walks than coefficients.
  const auto solve = [](const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
    Fit fit;
    const Eigen::Index p = X.cols();
    const Eigen::MatrixXd normal = X.transpose() * X + 1e-9 * Eigen::MatrixXd::Identity(p, p);
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
    const Eigen::VectorXd beta = ldlt.solve(X.transpose() * y);
    fit.coefficients.assign(beta.data(), beta.data() + p);
    const Eigen::Index n = X.rows();
    fit.determined = n > p;
    if (fit.determined) {
      fit.residual_variance = (y - X * beta).squaredNorm() / static_cast<double>(n - p);
      const Eigen::MatrixXd covariance =
          fit.residual_variance * ldlt.solve(Eigen::MatrixXd::Identity(p, p));
      fit.covariance.assign(covariance.data(), covariance.data() + p * p);  // symmetric
    }
    return fit;
  };
  {
    Eigen::MatrixXd X(static_cast<Eigen::Index>(samples_.size()), 3);
    Eigen::VectorXd y(X.rows());
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      X.row(static_cast<Eigen::Index>(i)) =
          terms1d((samples_[i].roughness - r_mean_) / r_scale_).transpose();
      y(static_cast<Eigen::Index>(i)) = samples_[i].cot;
    }
    fit1d_ = solve(X, y);
  }
  fit2d_ = Fit{};
  if (with_hardness_ > 0) {
    Eigen::MatrixXd X(with_hardness_, 6);
    Eigen::VectorXd y(with_hardness_);
    Eigen::Index row = 0;
    for (const CotSample& s : samples_) {
      if (s.hardness != 0.0) {
        X.row(row) = terms2d((s.roughness - r_mean_) / r_scale_, (s.hardness - h_mean_) / h_scale_)
                         .transpose();
        y(row++) = s.cot;
      }
    }
    fit2d_ = solve(X, y);
  }
}

CotPrediction CellCotModel::predict(double roughness, double hardness) const {
  CotPrediction prediction;
  if (samples_.empty()) {
    prediction.cot = kInfinity;
    prediction.sd_mean = prediction.sd_walk = kInfinity;
    return prediction;
  }
  // Hardness not asked or never sensed, or too few walks to fix the 2-D fit: the roughness-only
  // model answers (an undetermined degree-2 surface extrapolates wildly).
  const bool roughness_only = hardness == 0.0 || with_hardness_ == 0 || !fit2d_.determined;
  const Fit& fit = roughness_only ? fit1d_ : fit2d_;
  Eigen::VectorXd x;
  if (roughness_only) {
    // Clamped to the roughness fitted, as the robot's 1-D model is.
    x = terms1d((std::clamp(roughness, r_min_, r_max_) - r_mean_) / r_scale_);
    prediction.samples = static_cast<int>(samples_.size());
  } else {
    // Clamped to the features fitted as well: the robot's 2-D model extrapolated, but a
    // degree-2 surface fitted to a few terrains predicts nonsense (even below zero) outside them.
    x = terms2d((std::clamp(roughness, r_min_, r_max_) - r_mean_) / r_scale_,
                (std::clamp(hardness, h_min_, h_max_) - h_mean_) / h_scale_);
    prediction.samples = with_hardness_;
    prediction.extrapolated =
        roughness < r_min_ || roughness > r_max_ || hardness < h_min_ || hardness > h_max_;
  }
  prediction.roughness_only = roughness_only;
  const Eigen::Map<const Eigen::VectorXd> beta(fit.coefficients.data(), x.size());
  prediction.cot = x.dot(beta);
  if (fit.determined) {
    const Eigen::Map<const Eigen::MatrixXd> covariance(fit.covariance.data(), x.size(), x.size());
    const double variance_mean = std::max(0.0, x.dot(covariance * x));
    prediction.sd_mean = std::sqrt(variance_mean);
    prediction.sd_walk = std::sqrt(variance_mean + fit.residual_variance);
  } else {
    prediction.sd_mean = prediction.sd_walk = kInfinity;
  }
  return prediction;
}

void CotMapModel::add(GridCell cell, const CotSample& sample) {
  DYRET_DEMAND(cell.femur >= 0 && cell.femur < 5 && cell.tibia >= 0 && cell.tibia < 5);
  cells_[static_cast<std::size_t>(cell.index())].add(sample);
}

std::array<CotPrediction, 25> CotMapModel::predict(double roughness, double hardness) const {
  std::array<CotPrediction, 25> map;
  for (std::size_t i = 0; i < map.size(); ++i) {
    map[i] = cells_[i].predict(roughness, hardness);
  }
  return map;
}

}  // namespace dyret
