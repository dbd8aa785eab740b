// The whole of what `dyret-cli report --json` says of a run, less where the file is: two runs
// that are the same run give the same text, bit for bit (numbers print exactly).
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "tests/support/cli_runner.h"

namespace dyret::test {

inline std::string wholeReport(const std::filesystem::path& run) {
  const CliRun report = cli("report " + run.string() + " --json");
  EXPECT_EQ(report.exit_code, 0) << run << ": " << report.err;
  if (report.exit_code != 0) {
    return "report failed: " + report.err;
  }
  auto json = nlohmann::json::parse(report.out);
  json.erase("run");
  return json.dump();
}

}  // namespace dyret::test
