#include "engine/gait/gait_planner.h"

#include <gtest/gtest.h>

#include "engine/gait/wag.h"
#include "tests/support/gait_fixtures.h"

namespace dyret {
namespace {

using test::gaitWithoutWag;

TEST(GaitPlanner, SpreadsAndMirrorsTheFeet) {
  const GaitPlanner planner(gaitWithoutWag(), Morphology{});
  // FL at leg phase 0 sits on the front ground point, 80 mm outwards.
  const Eigen::Vector3d fl = planner.footTarget(Leg::kFrontLeft, 0.0);
  EXPECT_NEAR(fl.x(), -80.0, 1e-9);
  EXPECT_NEAR(fl.y(), 92.5, 1e-9);
  EXPECT_NEAR(fl.z(), -430.0, 1e-9);
  // FR is half a period later; right legs are mirrored (outwards is +x).
  const Eigen::Vector3d fr = planner.footTarget(Leg::kFrontRight, 0.5);
  EXPECT_NEAR(fr.x(), 80.0, 1e-9);
  EXPECT_NEAR(fr.y(), 92.5, 1e-9);
  // A spline point with x = +10 (inwards) lands 70 mm from the coxa on both sides.
  VariableComplexityGait inward;
  inward.air2_mm = {10, 0, 50};
  const GaitPlanner vc(inward, Morphology{});
  double left_min = 1e9, right_max = -1e9;
  for (int i = 0; i < 1000; ++i) {
    left_min = std::min(left_min, std::abs(vc.footTarget(Leg::kFrontLeft, i / 1000.0).x()));
    right_max = std::max(right_max, -std::abs(vc.footTarget(Leg::kFrontRight, i / 1000.0).x()));
  }
  EXPECT_NEAR(left_min, 70.0, 0.1);
  EXPECT_NEAR(-right_max, 70.0, 0.1);
}

TEST(GaitPlanner, FeetNeverGoBelowTheGround) {
  const Morphology tall = Morphology::fractionOfRange(0.8, MorphologyLimits{});
  const GaitPlanner planner(HighLevelGait{}, tall);
  for (Leg leg : kAllLegs) {
    EXPECT_NEAR(planner.groundHeightMm(leg), -430 - 0.8 * (40 + 76), 1e-9);
    double lowest = 0.0;
    for (int i = 0; i < 1000; ++i) {
      lowest = std::min(lowest, planner.footTarget(leg, i / 1000.0).z());
    }
    EXPECT_NEAR(lowest, planner.groundHeightMm(leg), 1e-9);
  }
}

TEST(GaitPlanner, OneFootInTheAirAtATime) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{});
  for (int i = 0; i < 1000; ++i) {
    int in_air = 0;
    for (Leg leg : kAllLegs) {
      in_air += planner.inSwing(leg, i / 1000.0) ? 1 : 0;
    }
    EXPECT_LE(in_air, 1);
  }
}

TEST(GaitPlanner, WagIsAddedToEveryFoot) {
  const HighLevelGait gait;  // base gait, Ax 15, Ay 10
  const GaitPlanner with(gait, Morphology{});
  const GaitPlanner without(gaitWithoutWag(), Morphology{});
  for (double t : {0.0, 0.13, 0.5, 0.77}) {
    const Eigen::Vector2d wag = wagOffset(wagParams(gait), t);
    for (Leg leg : kAllLegs) {
      const Eigen::Vector3d d = with.footTarget(leg, t) - without.footTarget(leg, t);
      EXPECT_NEAR(d.x(), wag.x(), 1e-9);
      EXPECT_NEAR(d.y(), wag.y(), 1e-9);
      EXPECT_NEAR(d.z(), 0.0, 1e-9);
    }
  }
}

TEST(GaitPlanner, StanceFeetMoveBackwardsForwardAndForwardsInReverse) {
  const GaitPlanner forward(gaitWithoutWag(), Morphology{});
  const GaitPlanner reverse(gaitWithoutWag(), Morphology{}, {}, WalkDirection::kReverse);
  for (Leg leg : kAllLegs) {
    for (const GaitPlanner* p : {&forward, &reverse}) {
      // A phase early in this leg's stance.
      const double t0 = 0.1 - legPhaseOffset(leg, p->direction());
      const double dy = p->footTarget(leg, t0 + 0.01).y() - p->footTarget(leg, t0).y();
      if (p == &forward) {
        EXPECT_LT(dy, 0.0);
      } else {
        EXPECT_GT(dy, 0.0);
      }
    }
  }
}

TEST(GaitPlanner, RestTargetsStandUnderTheHips) {
  const GaitPlanner planner(HighLevelGait{}, Morphology{}, GroundHeightRule::fixed(-485));
  EXPECT_EQ(planner.restTarget(Leg::kFrontLeft), Eigen::Vector3d(-80, 0, -485));
  EXPECT_EQ(planner.restTarget(Leg::kBackRight), Eigen::Vector3d(80, 0, -485));
}

TEST(GaitPlanner, TheRearLegOffsetMovesTheTrailingPairBeforeAReverseWalkMirrorsIt) {
  // The robot's controller until 2019-09 (BSplineGait::getPosition): y += rearLegOffset on legs
  // 2 and 3 walking forward, on legs 0 and 1 in reverse, then y = -y in reverse.
  const ControllerRules rules(GroundHeightRule::thesis(), -30.0);
  for (WalkDirection direction : {WalkDirection::kForward, WalkDirection::kReverse}) {
    const GaitPlanner plain(HighLevelGait{}, Morphology{}, GroundHeightRule::thesis(), direction);
    const GaitPlanner offset(HighLevelGait{}, Morphology{}, rules, direction);
    const bool reverse = direction == WalkDirection::kReverse;
    for (double phase : {0.0, 0.3, 0.85}) {
      for (Leg leg : kAllLegs) {
        const Eigen::Vector3d a = plain.footTarget(leg, phase);
        const Eigen::Vector3d b = offset.footTarget(leg, phase);
        const bool trailing = reverse ? isFrontLeg(leg) : !isFrontLeg(leg);
        const double expected_dy = trailing ? (reverse ? 30.0 : -30.0) : 0.0;
        EXPECT_NEAR(b.y() - a.y(), expected_dy, 1e-12) << legCode(leg) << " " << phase;
        EXPECT_EQ(b.x(), a.x());
        EXPECT_EQ(b.z(), a.z());
      }
    }
  }
}

TEST(GaitPlanner, AFixedLiftDurationOverridesTheGaitsAsTheControllerOf2018Did) {
  // BSplineGait of 2017-12-29 to 2018-10-02: ground share 0.90 whatever the gait's liftDuration.
  HighLevelGait gait;
  gait.lift_duration = 0.2;
  ControllerRules rules(GroundHeightRule::thesis(), -30.0);
  rules.fixed_lift_duration = 0.1;
  const GaitPlanner own(gait, Morphology{}, GroundHeightRule::thesis());
  const GaitPlanner fixed(gait, Morphology{}, rules);
  const auto swingShare = [](const GaitPlanner& planner) {
    int in_swing = 0;
    for (int i = 0; i < 10000; ++i) {
      in_swing += planner.inSwing(Leg::kFrontLeft, (i + 0.5) / 10000.0) ? 1 : 0;
    }
    return in_swing / 10000.0;
  };
  EXPECT_NEAR(swingShare(own), 0.2, 1e-4);
  EXPECT_NEAR(swingShare(fixed), 0.1, 1e-4);
  // The stance covers the same step in 90 % of the period: the foot moves 8/9 as fast.
  const double dt = 0.01;
  const double own_speed =
      own.footTarget(Leg::kFrontLeft, 0.4).y() - own.footTarget(Leg::kFrontLeft, 0.4 + dt).y();
  const double fixed_speed =
      fixed.footTarget(Leg::kFrontLeft, 0.4).y() - fixed.footTarget(Leg::kFrontLeft, 0.4 + dt).y();
  EXPECT_NEAR(fixed_speed / own_speed, 0.8 / 0.9, 0.02);
}

}  // namespace
}  // namespace dyret
