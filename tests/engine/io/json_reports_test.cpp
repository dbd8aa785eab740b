// The JSON record of an evaluation's environment holds every described field, with the values
// the evaluation ran with (a re-evaluation stores it beside its results).
#include "engine/io/json_reports.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "engine/eval/environment_fields.h"
#include "engine/sim/sim_fields.h"

namespace dyret {
namespace {

TEST(EnvironmentJson, EveryDescribedFieldIsRecordedWithItsValue) {
  EvaluationEnvironment e;
  e.surface = *findSurfacePreset("gravel");
  e.voltage_v = 11.5;
  e.terrain_seed = 77;
  e.sim.time_step_s = 0.002;
  e.sim.solver_iterations = 30;
  const nlohmann::json json = nlohmann::json::parse(environmentJson(e, "p4"));
  for (const auto& f : environmentFields()) {
    EXPECT_TRUE(json.contains(f.key)) << f.key;
  }
  for (const auto& f : simFields()) {
    EXPECT_TRUE(json.at("sim").contains(f.key)) << f.key;
  }
  EXPECT_EQ(json.at("voltage_v").get<double>(), 11.5);
  EXPECT_EQ(json.at("terrain_seed").get<std::int64_t>(), 77);
  EXPECT_EQ(json.at("sim").at("time_step_s").get<double>(), 0.002);
  EXPECT_EQ(json.at("sim").at("solver_iterations").get<int>(), 30);
  EXPECT_EQ(json.at("surface").get<std::string>(), "gravel");
  EXPECT_EQ(json.at("protocol").get<std::string>(), "p4");
}

TEST(EnvironmentFields, TheDefaultsLieInTheirRanges) {
  const EvaluationEnvironment e;
  for (const auto& f : environmentFields()) {
    EXPECT_GE(f.number(e), f.min) << f.key;
    EXPECT_LE(f.number(e), f.max) << f.key;
  }
  const SimConfig s;
  for (const auto& f : simFields()) {
    if (f.kind == ConfigField<SimConfig>::Kind::kChoice) {
      EXPECT_NE(std::find(f.choices.begin(), f.choices.end(), f.choice(s)), f.choices.end());
      continue;
    }
    EXPECT_GE(f.number(s), f.min) << f.key;
    EXPECT_LE(f.number(s), f.max) << f.key;
  }
}

}  // namespace
}  // namespace dyret
