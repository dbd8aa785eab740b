// dyret-cli bench: every figure is reported as a number (a whole benchmark run, so slow).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

TEST(CliBench, ReportsEveryFigure) {
  const CliRun run = cli("bench --json --repeats 1 --batch 2 --memory-evaluations 10");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key :
       {"real_time_factor_median", "real_time_factor_min", "steps_per_s_median",
        "evaluations_per_s_1_thread", "evaluations_per_s_2_threads", "fidelity_speed_rel_err",
        "fidelity_stability_rel_err", "physics_step_s", "rss_growth_rel"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    EXPECT_TRUE(json[key].is_number()) << key;
  }
  EXPECT_GT(json["real_time_factor_median"].get<double>(), 1.0);
}

TEST(CliBench, RefusesABadSeedCountForThePhysicsSettings) {
  const CliRun run = cli("bench --physics-settings --settings-seeds 0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--settings-seeds"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace dyret
