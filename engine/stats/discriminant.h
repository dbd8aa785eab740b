// Fisher's linear discriminant between two groups of samples, reduced to one dimension and
// compared there (as the thesis' P3 compared the evolved morphologies and controllers).
#pragma once

#include <string>
#include <vector>

#include "engine/stats/nonparametric.h"

namespace dyret {

/// Two groups' samples of the same named variables: a[i][j] is sample i's variable j.
struct DiscriminantInput {
  std::vector<std::string> names;
  std::vector<std::vector<double>> a;
  std::vector<std::vector<double>> b;
};

struct DiscriminantResult {
  /// Variables used (those that vary within or between the groups) and their weights on the
  /// discriminant axis, for standardised variables (unit length, group A's side positive).
  std::vector<std::string> names;
  std::vector<double> weights;
  std::vector<double> a;  ///< each sample projected on the axis
  std::vector<double> b;
  MannWhitneyResult test;  ///< of the projections (optimistic: the axis is fitted on them)
  double cliffs_delta{0.0};
  /// Leave-one-out accuracy: each sample classified by an axis fitted without it (an honest
  /// figure of how separable the groups are; 0.5 is chance).
  double leave_one_out_accuracy{0.5};
  bool defined{false};  ///< false when no variable varies or a group has < 2 samples
};

/// Fisher's discriminant w = Sw^-1 (mean_a - mean_b) on standardised variables, with a small
/// ridge on Sw so that collinear variables (more variables than samples) still give an axis.
DiscriminantResult fisherDiscriminant(const DiscriminantInput& input);

}  // namespace dyret
