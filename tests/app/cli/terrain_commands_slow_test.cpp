// A P6 baseline on two terrain boxes through the real dyret-cli, resumed, and its map queried.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

TEST(CliTerrain, ABaselineOfTwoBoxesResumesAndItsMapAnswers) {
  const auto dir = test::scratchDir("cli-terrain-baseline");
  const std::string base = (dir / "base.db").string();
  const std::string command =
      "terrain baseline concrete,gravel --seeds 1 --protocol p4 --threads 2 --out " + base;
  const CliRun first = cli(command);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("50 walks"), std::string::npos) << first.out;
  // Again: nothing left to walk.
  const CliRun again = cli(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("50/50 walks"), std::string::npos) << again.err;

  const CliRun model = cli("terrain model " + base + " --json --query 60,130");
  ASSERT_EQ(model.exit_code, 0) << model.err;
  const auto json = nlohmann::json::parse(model.out);
  EXPECT_EQ(json["walks"], 50);
  ASSERT_EQ(json["surfaces"].size(), 2U);
  // Gravel is sensed rougher than concrete.
  EXPECT_GT(json["surfaces"][1]["roughness_mse_mm2"].get<double>(),
            10 * json["surfaces"][0]["roughness_mse_mm2"].get<double>());
  ASSERT_EQ(json["predictions"].size(), 25U);
  for (const auto& p : json["predictions"]) {
    EXPECT_EQ(p["walks"], 2) << p;
    EXPECT_TRUE(p["roughness_only"].get<bool>()) << p;  // 2 walks fix no surface fit
  }
  EXPECT_FALSE(json["best_cell"].is_null());
  const CliRun text = cli("terrain model " + base + " --query 60,130");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("best: femur"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace dyret
