#include "engine/stats/discriminant.h"

#include <Eigen/Dense>
#include <cmath>

namespace dyret {

namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

/// The discriminant axis of two standardised sample matrices (rows are samples).
Vector fisherAxis(const Matrix& a, const Matrix& b) {
  const Vector mean_a = a.colwise().mean();
  const Vector mean_b = b.colwise().mean();
  const Matrix ca = a.rowwise() - mean_a.transpose();
  const Matrix cb = b.rowwise() - mean_b.transpose();
  Matrix within = ca.transpose() * ca + cb.transpose() * cb;
  const double ridge = 1e-6 * std::max(within.trace() / double(within.rows()), 1e-12);
  within.diagonal().array() += ridge;
  Vector w = within.ldlt().solve(mean_a - mean_b);
  const double norm = w.norm();
  if (norm > 0.0 && std::isfinite(norm)) {
    w /= norm;
  }
  return w;
}

}  // namespace

DiscriminantResult fisherDiscriminant(const DiscriminantInput& input) {
  DiscriminantResult result;
  const std::size_t na = input.a.size();
  const std::size_t nb = input.b.size();
  if (na < 2 || nb < 2) {
    return result;
  }
  // Keep the variables that vary; standardise them by their overall spread.
  std::vector<std::size_t> used;
  std::vector<double> centre;
  std::vector<double> scale;
  for (std::size_t j = 0; j < input.names.size(); ++j) {
    double sum = 0.0;
    for (const auto& s : input.a)
      sum += s[j];
    for (const auto& s : input.b)
      sum += s[j];
    const double mean = sum / double(na + nb);
    double ss = 0.0;
    for (const auto& s : input.a)
      ss += (s[j] - mean) * (s[j] - mean);
    for (const auto& s : input.b)
      ss += (s[j] - mean) * (s[j] - mean);
    const double sd = std::sqrt(ss / double(na + nb - 1));
    if (sd > 1e-12 * std::max(1.0, std::abs(mean))) {
      used.push_back(j);
      centre.push_back(mean);
      scale.push_back(sd);
    }
  }
  if (used.empty()) {
    return result;
  }
  const auto matrixOf = [&](const std::vector<std::vector<double>>& samples) {
    Matrix m(samples.size(), used.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      for (std::size_t k = 0; k < used.size(); ++k) {
        m(i, k) = (samples[i][used[k]] - centre[k]) / scale[k];
      }
    }
    return m;
  };
  const Matrix a = matrixOf(input.a);
  const Matrix b = matrixOf(input.b);
  const Vector w = fisherAxis(a, b);
  for (std::size_t k = 0; k < used.size(); ++k) {
    result.names.push_back(input.names[used[k]]);
    result.weights.push_back(w[k]);
  }
  const Vector pa = a * w;
  const Vector pb = b * w;
  result.a.assign(pa.data(), pa.data() + pa.size());
  result.b.assign(pb.data(), pb.data() + pb.size());
  result.test = mannWhitneyU(result.a, result.b);
  result.cliffs_delta = cliffsDelta(result.a, result.b);

  // Leave one out: fit without the sample, classify it by the nearer projected group mean.
  Matrix all(na + nb, used.size());
  all << a, b;
  int correct = 0;
  for (std::size_t out = 0; out < na + nb; ++out) {
    const bool in_a = out < na;
    if ((in_a && na < 3) || (!in_a && nb < 3)) {
      continue;  // its group would have one sample left: count it as a miss
    }
    Matrix ra(in_a ? na - 1 : na, used.size());
    Matrix rb(in_a ? nb : nb - 1, used.size());
    std::size_t ia = 0;
    std::size_t ib = 0;
    for (std::size_t i = 0; i < na + nb; ++i) {
      if (i == out)
        continue;
      if (i < na) {
        ra.row(ia++) = all.row(i);
      } else {
        rb.row(ib++) = all.row(i);
      }
    }
    const Vector axis = fisherAxis(ra, rb);
    const double ma = (ra * axis).mean();
    const double mb = (rb * axis).mean();
    const double x = all.row(out).dot(axis);
    const bool says_a = std::abs(x - ma) < std::abs(x - mb);
    correct += says_a == in_a ? 1 : 0;
  }
  result.leave_one_out_accuracy = double(correct) / double(na + nb);
  result.defined = true;
  return result;
}

}  // namespace dyret
