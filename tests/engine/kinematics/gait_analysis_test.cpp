#include "engine/kinematics/gait_analysis.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(GaitAnalysis, BaseGaitIsReachableAtItsTheoreticalSpeed) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  const GaitAnalysis a = analyzeGait(planner, dyretLegGeometries(Morphology{}));
  EXPECT_TRUE(a.reachable);
  EXPECT_EQ(a.unreachable_samples, 0);
  EXPECT_NEAR(a.theoretical_speed_m_per_min, 3.0525, 1e-9);
  EXPECT_TRUE(a.within_speed_cap);
  for (int joint = 0; joint < 3; ++joint) {
    EXPECT_GT(a.peak_rpm[joint], 0.0);
    EXPECT_LT(a.peak_rpm[joint], 100.0);
  }
  EXPECT_DOUBLE_EQ(a.servo_limit_rpm[0], 78.0);
  EXPECT_DOUBLE_EQ(a.servo_limit_rpm[1], 55.0);
  EXPECT_DOUBLE_EQ(a.guideline_rpm, 25.0);
}

// The editor, `gait show --samples N` and the run reader must agree on a gait's peak joint speed:
// it is taken between poses at the controller's rate, whatever the sampling of reachability.
TEST(GaitAnalysis, PeakJointSpeedDoesNotDependOnTheSampling) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  const auto legs = dyretLegGeometries(Morphology{});
  const GaitAnalysis coarse = analyzeGait(planner, legs, kNominalSupplyV, 100);
  for (int samples : {400, 2000, 20000}) {
    const GaitAnalysis fine = analyzeGait(planner, legs, kNominalSupplyV, samples);
    for (int joint = 0; joint < 3; ++joint) {
      EXPECT_EQ(fine.peak_rpm[joint], coarse.peak_rpm[joint]) << samples << " joint " << joint;
    }
  }
}

TEST(GaitAnalysis, ServoLimitsAreTheRevisionsServos) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  const LegServos mx64at{&kMx64at, &kMx64at, &kMx64at};
  const GaitAnalysis a = analyzeGait(planner, dyretLegGeometries(Morphology{}), kNominalSupplyV,
                                     200, LegJointLimits{}, mx64at);
  EXPECT_DOUBLE_EQ(a.servo_limit_rpm[1], kMx64at.noLoadRpm(kNominalSupplyV));
  EXPECT_DOUBLE_EQ(a.servo_limit_rpm[2], kMx64at.noLoadRpm(kNominalSupplyV));
}

TEST(GaitAnalysis, JointSpeedScalesWithFrequency) {
  HighLevelGait slow;
  HighLevelGait fast = slow;
  fast.frequency_hz = 2 * slow.frequency_hz;
  const auto legs = dyretLegGeometries(Morphology{});
  const GaitAnalysis a = analyzeGait(GaitPlanner(slow, Morphology{}), legs);
  const GaitAnalysis b = analyzeGait(GaitPlanner(fast, Morphology{}), legs);
  // Twice the frequency, half the poses per period at 50 Hz: about twice the speed.
  for (int joint = 0; joint < 3; ++joint) {
    EXPECT_NEAR(b.peak_rpm[joint], 2 * a.peak_rpm[joint], 0.05 * a.peak_rpm[joint]);
  }
}

TEST(GaitAnalysis, FastLongStepsBreakTheCapAndTheServoLimit) {
  HighLevelGait gait;
  gait.step_length_mm = 300;
  gait.frequency_hz = 2.0;
  const GaitAnalysis a = analyzeGait(GaitPlanner(gait, Morphology{}), dyretLegGeometries({}));
  EXPECT_NEAR(a.theoretical_speed_m_per_min, 36.0, 1e-9);
  EXPECT_FALSE(a.within_speed_cap);
  EXPECT_FALSE(a.within_servo_limits);
  EXPECT_FALSE(a.feasible());
}

TEST(GaitAnalysis, AGroundBelowTheLegsReachIsUnreachable) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{}, GroundHeightRule::fixed(-560));
  const GaitAnalysis a = analyzeGait(planner, dyretLegGeometries(Morphology{}));
  EXPECT_FALSE(a.reachable);
  EXPECT_GT(a.unreachable_samples, 0);
  ASSERT_TRUE(a.first_unreachable.has_value());
  EXPECT_EQ(a.first_unreachable->status, IkStatus::kOutOfReach);
  // The same ground is fine for the longest legs.
  const Morphology longest = Morphology::uniform(50, 95, MorphologyLimits{});
  const GaitPlanner tall(HighLevelGait{}, longest, GroundHeightRule::fixed(-560));
  EXPECT_TRUE(analyzeGait(tall, dyretLegGeometries(longest)).reachable);
}

TEST(GaitAnalysis, LowerVoltageLowersTheServoLimit) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  const auto legs = dyretLegGeometries(Morphology{});
  const GaitAnalysis high = analyzeGait(planner, legs, 14.8);
  const GaitAnalysis low = analyzeGait(planner, legs, 12.0);
  EXPECT_DOUBLE_EQ(low.servo_limit_rpm[0], 63.0);
  EXPECT_DOUBLE_EQ(low.servo_limit_rpm[2], 45.0);
  EXPECT_LT(low.servo_limit_rpm[1], high.servo_limit_rpm[1]);
  EXPECT_EQ(low.peak_rpm, high.peak_rpm);
}

}  // namespace
}  // namespace dyret

#include "engine/gait/gait_fields.h"

namespace dyret {
namespace {

// What an editor marks is named as the gait's own fields are (a renamed field breaks this).
TEST(GaitAnalysis, FieldsAtFaultAreFieldsOfTheGait) {
  GaitAnalysis broken;
  broken.within_speed_cap = false;
  broken.within_servo_limits = false;
  broken.reachable = false;
  for (const GaitParams& gait : {GaitParams{HighLevelGait{}}, GaitParams{VariableComplexityGait{}}}) {
    const auto fields = fieldsAtFault(gait, broken);
    EXPECT_EQ(fields.size(), 3U);
    for (const std::string& name : fields) {
      bool known = false;
      for (const GaitField& field : gaitFields(gait)) {
        known = known || field.key == name;
      }
      EXPECT_TRUE(known) << name;
    }
  }
  GaitAnalysis fine;
  fine.within_speed_cap = fine.within_servo_limits = fine.reachable = true;
  EXPECT_TRUE(fieldsAtFault(HighLevelGait{}, fine).empty());
}

}  // namespace
}  // namespace dyret
