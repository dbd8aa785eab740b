#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/stats/nonparametric.h"

namespace dyret {

/// One objective or gait/morphology parameter, compared between the final populations of two
/// groups of runs.
struct ComparedValue {
  std::string name;
  std::vector<double> a;
  std::vector<double> b;
  MannWhitneyResult test;
  double p_holm{1.0};  ///< Holm-adjusted over every value compared
  double cliffs_delta{0.0};
};

struct RunComparison {
  std::vector<std::string> runs_a;
  std::vector<std::string> runs_b;
  std::vector<ComparedValue> values;  ///< objectives first, then the parameters
};

/// Compares the final populations of two groups of runs (each of one or more runs of one
/// problem and objectives): Mann-Whitney U, Holm over all tests, Cliff's delta. Parameters are a
/// DyRET run's gait fields and front/rear leg extensions, or a test problem's genes.
/// @throws ConfigError when a run has no finished generation or the groups do not match;
/// StoreError for a bad run file
RunComparison compareRuns(const std::vector<std::filesystem::path>& a,
                          const std::vector<std::filesystem::path>& b);

}  // namespace dyret
