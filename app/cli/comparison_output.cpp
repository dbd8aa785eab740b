#include "app/cli/comparison_output.h"

#include <cstdio>

#include "engine/core/format.h"

namespace dyret::cli {

void printComparisonTable(const std::vector<ComparedValue>& values) {
  std::printf("%-28s %10s %10s %8s %9s %9s %8s\n", "", "median A", "median B", "U", "p", "p (Holm)",
              "delta");
  for (const ComparedValue& v : values) {
    std::printf("%-28s %10s %10s %8s %9s %9s %8s%s\n", v.name.c_str(),
                formatFixed(summarize(v.a).median, 3).c_str(),
                formatFixed(summarize(v.b).median, 3).c_str(), formatFixed(v.test.u, 1).c_str(),
                formatFixed(v.test.p_value, 4).c_str(), formatFixed(v.p_holm, 4).c_str(),
                formatFixed(v.cliffs_delta, 3).c_str(), v.p_holm < 0.05 ? "  *" : "");
  }
}

nlohmann::ordered_json comparisonJson(const std::vector<ComparedValue>& values) {
  nlohmann::ordered_json tests = nlohmann::ordered_json::array();
  for (const ComparedValue& v : values) {
    tests.push_back({{"name", v.name},
                     {"median_a", summarize(v.a).median},
                     {"median_b", summarize(v.b).median},
                     {"u", v.test.u},
                     {"p", v.test.p_value},
                     {"p_holm", v.p_holm},
                     {"exact", v.test.exact},
                     {"cliffs_delta", v.cliffs_delta}});
  }
  return tests;
}

}  // namespace dyret::cli
