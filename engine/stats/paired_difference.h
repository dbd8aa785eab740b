// engine/stats: the difference of two settings' results walked with the same noise seeds, and
// how well a few seeds pin it down. Depends on the standard library only.
#pragma once

#include <vector>

namespace dyret {

/// Student's t quantile at 0.975 (a two-sided 95 % interval) for `degrees_of_freedom` >= 1:
/// the tabulated values up to 30, the Cornish-Fisher expansion beyond (within 1e-4 there).
double studentT975(int degrees_of_freedom);

/// The mean of a[i] - b[i] over paired samples (the same seed walked two ways) and the half
/// width of its 95 % confidence interval. Pairing makes the interval right whether the two walks
/// of a seed stay alike (a converged walk) or part (a chaotic one, then the pairs are as good as
/// independent and the interval is as wide as theirs).
struct PairedDifference {
  int n{0};
  double mean{0.0};
  double half_width_95{0.0};  ///< 0 when every pair differs alike
  bool has_interval{false};   ///< false with fewer than two pairs: nothing to estimate it from
};

/// Needs a and b of the same, non-zero length.
PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace dyret
