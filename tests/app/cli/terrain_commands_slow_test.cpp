// A P6 baseline on two terrain boxes through the real dyret-cli, resumed, and its map queried;
// then the adaptation on a course of the two and its comparison.
#include <gtest/gtest.h>

#include <fstream>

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

  // A course of the two boxes, 1.5 m each: the robot adapts across it.
  const auto course = dir / "two.yaml";
  std::ofstream(course) << "format: dyret-course/1\nname: two\nstrips:\n"
                           "  - {surface: concrete, length_m: 1.5}\n"
                           "  - {surface: gravel, length_m: 1.5}\n";
  const std::string out_json = (dir / "adapt.json").string();
  const CliRun adapt = cli("terrain adapt " + course.string() + " --model " + base +
                           " --max-iterations 6 --out " + out_json);
  ASSERT_EQ(adapt.exit_code, 0) << adapt.err;
  EXPECT_NE(adapt.out.find("course two (3.0 m), adaptive from"), std::string::npos) << adapt.out;
  const auto run = nlohmann::json::parse(test::slurp(out_json));
  EXPECT_EQ(run["course"], "two");
  EXPECT_EQ(run["policy"], "adaptive");
  ASSERT_GE(run["iterations"].size(), 1U);
  const auto& walk0 = run["iterations"][0];
  EXPECT_EQ(walk0["cell"], run["start_cell"]);
  EXPECT_EQ(walk0["surface"], "concrete");
  EXPECT_GT(walk0["distance_m"].get<double>(), 0.1);
  EXPECT_FALSE(walk0["roughness_mse_mm2"].is_null());
  double distance = 0.0;
  for (const auto& it : run["iterations"]) {
    distance += it["distance_m"].get<double>() + it["transition_distance_m"].get<double>();
    // Legs move to a neighbour at most, and walk while they move.
    const int from = it["cell"], to = it["next_cell"];
    EXPECT_LE(std::abs(from % 5 - to % 5), 1);
    EXPECT_LE(std::abs(from / 5 - to / 5), 1);
    EXPECT_EQ(from != to, it["transition_walks"].get<int>() > 0) << it;
  }
  EXPECT_NEAR(run["distance_m"].get<double>(), distance, 1e-9);
  EXPECT_EQ(run["completed"].get<bool>(), distance >= 3.0);

  const CliRun compare = cli("terrain compare " + course.string() + " --model " + base +
                             " --seeds 2 --threads 2 --max-iterations 4 --json");
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  const auto report = nlohmann::json::parse(compare.out);
  EXPECT_EQ(report["static_cell"], run["start_cell"]);
  EXPECT_TRUE(report["unseen_surfaces"].empty());
  ASSERT_EQ(report["courses"].size(), 1U);
  for (const char* policy : {"adaptive", "static", "oracle"}) {
    EXPECT_EQ(report["courses"][0]["policies"][policy]["runs"], 2) << policy;
  }
  ASSERT_EQ(report["tests"].size(), 2U);  // adaptive vs static, adaptive vs oracle
  for (const auto& t : report["tests"]) {
    EXPECT_GE(t["holm_p"].get<double>(), t["p"].get<double>());
  }
  // The same runs on one thread: the same bits.
  const CliRun one_thread = cli("terrain compare " + course.string() + " --model " + base +
                                " --seeds 2 --threads 1 --max-iterations 4 --json");
  ASSERT_EQ(one_thread.exit_code, 0) << one_thread.err;
  EXPECT_EQ(nlohmann::json::parse(one_thread.out), report);
  const CliRun table = cli("terrain compare " + course.string() + " --model " + base +
                           " --seeds 2 --threads 2 --max-iterations 2");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("| two | adaptive | 2 |"), std::string::npos) << table.out;
}

}  // namespace
}  // namespace dyret
