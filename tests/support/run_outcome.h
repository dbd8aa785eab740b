// What two runs must agree on to be the same run: read through `dyret-cli report --json`.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "tests/support/cli_runner.h"

namespace dyret::test {

/// The final population's ids and objectives, and the hypervolumes, as one string.
inline std::string runOutcome(const std::filesystem::path& run) {
  const CliRun report = cli("report " + run.string() + " --json");
  EXPECT_EQ(report.exit_code, 0) << report.err;
  const auto json = nlohmann::json::parse(report.out);
  nlohmann::json summary;
  summary["final_hypervolume"] = json["final_hypervolume"];
  for (const auto& g : json["generations"]) {
    summary["hypervolumes"].push_back(g["hypervolume"]);
  }
  summary["population"] = json["generations"].back()["population"];
  return summary.dump();
}

}  // namespace dyret::test
