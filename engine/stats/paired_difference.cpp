#include "engine/stats/paired_difference.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace dyret {

double studentT975(int degrees_of_freedom) {
  static constexpr std::array<double, 30> kTable = {
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (degrees_of_freedom < 1) {
    throw std::invalid_argument("studentT975: degrees of freedom must be at least 1");
  }
  if (degrees_of_freedom <= int(kTable.size())) {
    return kTable[std::size_t(degrees_of_freedom - 1)];
  }
  // Cornish-Fisher: the normal quantile corrected in powers of 1/df.
  const double z = 1.959963984540054;
  const double v = degrees_of_freedom;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw std::invalid_argument("pairedDifference: needs two samples of the same, non-zero size");
  }
  PairedDifference d;
  d.n = int(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    d.mean += (a[i] - b[i]) / d.n;
  if (d.n < 2)
    return d;
  double squares = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double deviation = a[i] - b[i] - d.mean;
    squares += deviation * deviation;
  }
  const double standard_error = std::sqrt(squares / (d.n - 1) / d.n);
  d.half_width_95 = studentT975(d.n - 1) * standard_error;
  d.has_interval = true;
  return d;
}

}  // namespace dyret
