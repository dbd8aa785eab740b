// engine/stats: Mann-Whitney U (+ Holm correction), Cliff's delta and summaries for
// re-evaluations and population comparisons. Depends on the standard library only.
#pragma once

#include <vector>

namespace dyret {

struct MannWhitneyResult {
  double u1{0.0};       ///< U of the first sample (pairs where it is larger, ties half)
  double u{0.0};        ///< min(U1, U2)
  double p_value{1.0};  ///< two-sided
  bool exact{false};    ///< exact distribution (small samples, no ties) or normal approximation
};

/// Mann-Whitney U test, two-sided. Exact p for samples without ties and n1 * n2 <= 400; otherwise
/// the normal approximation with tie and continuity correction. Needs both samples non-empty.
MannWhitneyResult mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

/// Holm-Bonferroni adjusted p-values, in the input order.
std::vector<double> holmAdjust(const std::vector<double>& p_values);

/// Cliff's delta: (#(a > b) - #(a < b)) / (n1 n2), in [-1, 1].
double cliffsDelta(const std::vector<double>& a, const std::vector<double>& b);

struct SampleSummary {
  int n{0};
  double mean{0.0};
  double sd{0.0};  ///< sample standard deviation (n - 1)
  double min{0.0};
  double median{0.0};
  double max{0.0};
};
SampleSummary summarize(std::vector<double> values);

}  // namespace dyret
