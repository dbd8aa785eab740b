#include "engine/kinematics/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dyret {
namespace {

// dyret-facts 4.2: target (-+80, 0, -485) with zero extension.
TEST(LegIk, ReproducesTheRobotsRestPose) {
  struct Case {
    Leg leg;
    double x;
    double coxa, femur, tibia;
  };
  const Case cases[] = {{Leg::kFrontLeft, -80, 0.1635, 0.3611, -0.6203},
                        {Leg::kFrontRight, 80, -0.1635, 0.3611, -0.6203},
                        {Leg::kBackRight, 80, -0.1635, -0.3611, 0.6203},
                        {Leg::kBackLeft, -80, 0.1635, -0.3611, 0.6203}};
  for (const auto& c : cases) {
    const IkResult r = solveLegIk(c.leg, {c.x, 0, -485}, LegGeometry::dyret());
    ASSERT_TRUE(r.reachable()) << legCode(c.leg);
    EXPECT_TRUE(r.withinLimits());
    EXPECT_NEAR(r.angles.coxa_rad, c.coxa, 1e-3) << legCode(c.leg);
    EXPECT_NEAR(r.angles.femur_rad, c.femur, 1e-3) << legCode(c.leg);
    EXPECT_NEAR(r.angles.tibia_rad, c.tibia, 1e-3) << legCode(c.leg);
  }
}

TEST(LegIk, ForwardOfInverseIsTheTargetOverTheWorkspace) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coxa(-0.6, 0.6), femur(-1.2, 1.2), knee(0.15, 2.5);
  std::uniform_real_distribution<double> femur_ext(0, 50), tibia_ext(0, 95);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const LegGeometry g = LegGeometry::dyret({femur_ext(rng), tibia_ext(rng)});
    for (Leg leg : kAllLegs) {
      // A foot position the leg can reach, in its own knee configuration.
      const double k = knee(rng);
      const LegAngles a{coxa(rng), femur(rng), isFrontLeg(leg) ? -k : k};
      const Eigen::Vector3d target = legForwardKinematics(a, g);
      if (target.z() > -50) {
        continue;  // keep to feet below the hip, where the leg works
      }
      const IkResult r = solveLegIk(leg, target, g, {-10, 10});
      ASSERT_TRUE(r.reachable()) << target.transpose();
      const Eigen::Vector3d back = legForwardKinematics(r.angles, g);
      ASSERT_LT((back - target).norm(), 0.01) << target.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 50000);
}

TEST(LegIk, FrontKneesBehindTheHipRearKneesInFront) {
  for (Leg leg : kAllLegs) {
    const double x = isRightLeg(leg) ? 80 : -80;
    const IkResult r = solveLegIk(leg, {x, 30, -450}, LegGeometry::dyret());
    ASSERT_TRUE(r.reachable());
    // The knee's forward position (femur end): y = -Lf sin(femur).
    const double knee_y = -185.0 * std::sin(r.angles.femur_rad);
    if (isFrontLeg(leg)) {
      EXPECT_LT(r.angles.tibia_rad, 0.0);
      EXPECT_LT(knee_y, 30.0);
    } else {
      EXPECT_GT(r.angles.tibia_rad, 0.0);
      EXPECT_GT(knee_y, 30.0);
    }
  }
}

TEST(LegIk, UnreachableTargetsAreResults) {
  const LegGeometry g = LegGeometry::dyret();
  EXPECT_EQ(solveLegIk(Leg::kFrontLeft, {-80, 0, -900}, g).status, IkStatus::kOutOfReach);
  EXPECT_EQ(solveLegIk(Leg::kFrontLeft, {0, 0, -72}, g).status, IkStatus::kOutOfReach);
  EXPECT_EQ(solveLegIk(Leg::kFrontLeft, {0, 0, 0}, g).status, IkStatus::kOutOfReach);
  EXPECT_EQ(solveLegIk(Leg::kFrontLeft, {std::nan(""), 0, -400}, g).status, IkStatus::kOutOfReach);
  // Longer legs reach further.
  EXPECT_EQ(solveLegIk(Leg::kFrontLeft, {0, 0, -600}, g).status, IkStatus::kOutOfReach);
  EXPECT_TRUE(solveLegIk(Leg::kFrontLeft, {0, 0, -600}, LegGeometry::dyret({50, 95})).reachable());
}

TEST(LegIk, AnglesBeyondTheLimitsAreFlagged) {
  // A high foot close to the hip needs a knee beyond 90 degrees.
  const IkResult r = solveLegIk(Leg::kFrontLeft, {-80, 0, -300}, LegGeometry::dyret());
  EXPECT_TRUE(r.reachable());
  EXPECT_FALSE(r.withinLimits());
  EXPECT_EQ(r.status, IkStatus::kBeyondJointLimits);
  EXPECT_LT(r.angles.tibia_rad, -1.57);
}

TEST(LegGeometry, AddsExtensionsAndIgnoresNegativeOnes) {
  const LegGeometry g = LegGeometry::dyret({10, 20});
  EXPECT_DOUBLE_EQ(g.femur_mm, 195.0);
  EXPECT_DOUBLE_EQ(g.tibia_mm, 275.0);
  EXPECT_DOUBLE_EQ(LegGeometry::dyret({-5, -5}).femur_mm, 185.0);
}

}  // namespace
}  // namespace dyret
