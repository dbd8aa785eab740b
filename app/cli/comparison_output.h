// How dyret-cli prints a comparison of final populations (compare, campaign report): a table
// of every objective and parameter, or its JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "engine/store/run_comparison.h"

namespace dyret::cli {

/// One row per value: medians, U, p, Holm's p, Cliff's delta, "*" where Holm's p < 0.05.
void printComparisonTable(const std::vector<ComparedValue>& values);

/// [{name, median_a, median_b, u, p, p_holm, exact, cliffs_delta}, ...]
nlohmann::ordered_json comparisonJson(const std::vector<ComparedValue>& values);

}  // namespace dyret::cli
