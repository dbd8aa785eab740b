#include "engine/gait/gait_fields.h"

#include <gtest/gtest.h>

#include <set>

namespace dyret {
namespace {

TEST(GaitFields, EveryFieldReadsAndWritesItsOwnValue) {
  for (GaitParams gait : {GaitParams{HighLevelGait{}}, GaitParams{VariableComplexityGait{}}}) {
    const auto& fields = gaitFields(gait);
    std::set<std::string> paths;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      EXPECT_TRUE(paths.insert(fields[i].path()).second) << fields[i].path();
      const double value = gaitFieldValue(gait, i);
      EXPECT_GE(value, fields[i].min) << fields[i].path();  // defaults are inside the ranges
      EXPECT_LE(value, fields[i].max) << fields[i].path();
      GaitParams changed = gait;
      setGaitFieldValue(changed, i, value + 1.25);
      EXPECT_DOUBLE_EQ(gaitFieldValue(changed, i), value + 1.25);
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (j != i) {
          EXPECT_DOUBLE_EQ(gaitFieldValue(changed, j), gaitFieldValue(gait, j));
        }
      }
    }
  }
  EXPECT_EQ(gaitFields("high_level").size(), 8U);
  EXPECT_EQ(gaitFields("variable_complexity").size(), 17U);
  EXPECT_EQ(gaitFields("variable_complexity")[3].path(), "air1_mm[1]");
}

TEST(GaitParams, SpeedAndNames) {
  EXPECT_EQ(controllerName(HighLevelGait{}), "high_level");
  EXPECT_EQ(controllerName(VariableComplexityGait{}), "variable_complexity");
  EXPECT_NEAR(theoreticalSpeedMPerMin(HighLevelGait{}), 3.0525, 1e-12);
  EXPECT_NEAR(theoreticalSpeedMPerMin(VariableComplexityGait{}), 150 * 0.25 * 0.06, 1e-12);
}

}  // namespace
}  // namespace dyret
