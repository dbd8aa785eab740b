#include "engine/gait/foot_path.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

// dyret-facts 2.3: base gait (g = 0.8), positions along the loop.
TEST(FootPath, BaseGaitReferencePositions) {
  const FootPath path = makeFootPath(HighLevelGait{});
  EXPECT_NEAR(path.atLegPhase(0.2).y(), 46.7, 0.5);
  EXPECT_NEAR(path.atLegPhase(0.4).y(), 0.6, 0.5);
  EXPECT_NEAR(path.atLegPhase(0.6).y(), -45.6, 0.5);
  const struct {
    double phase, y, z;
  } swing[] = {{0.85, -62.3, 67.2}, {0.9, 27.9, 70.4}, {0.95, 113.7, 39.5}};
  for (const auto& s : swing) {
    const Eigen::Vector3d p = path.atLegPhase(s.phase);
    EXPECT_NEAR(p.y(), s.y, 0.5) << s.phase;
    EXPECT_NEAR(p.z(), s.z, 0.5) << s.phase;
    EXPECT_NEAR(p.x(), 0.0, 1e-12);
  }
  EXPECT_FALSE(path.inSwing(0.79));
  EXPECT_TRUE(path.inSwing(0.8));
}

TEST(FootPath, TimeMapCoversStepLengthInStanceAndTheRestInSwing) {
  const FootPath path = makeFootPath(HighLevelGait{});
  EXPECT_DOUBLE_EQ(path.arcLengthAtLegPhase(0.0), 0.0);
  EXPECT_NEAR(path.arcLengthAtLegPhase(0.8), 185.0, 1e-9);
  EXPECT_NEAR(path.arcLengthAtLegPhase(0.4), 92.5, 1e-9);
  EXPECT_NEAR(path.arcLengthAtLegPhase(0.9), 185.0 + 0.5 * (path.spline().totalLength() - 185.0),
              1e-9);
}

TEST(VariableComplexity, AirPointsAreOrderedForTheShortestSpline) {
  const VariableComplexityGait defaults;
  const auto points = variableComplexityControlPoints(defaults);
  ASSERT_EQ(points.size(), 5U);
  EXPECT_EQ(points[0], Eigen::Vector3d(0, 50, 0));
  EXPECT_EQ(points[1], Eigen::Vector3d(0, -100, 0));
  // From the back ground point the loop goes back air (y -75), top, front air (y 75).
  EXPECT_EQ(points[2], defaults.air3_mm);
  EXPECT_EQ(points[3], defaults.air2_mm);
  EXPECT_EQ(points[4], defaults.air1_mm);

  // The order of the air points in the genome does not matter, nor that of the ground points.
  VariableComplexityGait shuffled = defaults;
  std::swap(shuffled.air1_mm, shuffled.air3_mm);
  std::swap(shuffled.ground_front_y_mm, shuffled.ground_back_y_mm);
  EXPECT_EQ(variableComplexityControlPoints(shuffled), points);
  EXPECT_NEAR(stepLengthMm(shuffled), 150.0, 1e-12);
}

TEST(VariableComplexity, ScalingActsInXAndYAboutTheStanceCentre) {
  VariableComplexityGait gait;
  gait.air2_mm = {10, 0, 50};
  gait.spline_scaling = 1.2;
  const auto points = variableComplexityControlPoints(gait);
  // Stance centre y = -25: the ground points move apart, z stays.
  EXPECT_NEAR(points[0].y(), -25 + 75 * 1.2, 1e-12);
  EXPECT_NEAR(points[1].y(), -25 - 75 * 1.2, 1e-12);
  EXPECT_NEAR(points[3].x(), 12.0, 1e-12);
  EXPECT_NEAR(points[3].z(), 50.0, 1e-12);
  EXPECT_NEAR(stepLengthMm(gait), 180.0, 1e-12);
}

}  // namespace
}  // namespace dyret
