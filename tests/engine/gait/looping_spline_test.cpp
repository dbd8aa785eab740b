#include "engine/gait/looping_spline.h"

#include <gtest/gtest.h>

#include "engine/gait/foot_path.h"

namespace dyret {
namespace {

LoopingSpline baseGaitSpline() {
  return LoopingSpline(highLevelControlPoints(HighLevelGait{}));
}

// dyret-facts 2.3: L = 185, H = 75, S = 50.
TEST(LoopingSpline, KnotsAndSegmentLengthsOfTheBaseGait) {
  const LoopingSpline spline = baseGaitSpline();
  const std::vector<double> knots = {0, 1.356, 2.061, 3.037, 4.271, 5};
  ASSERT_EQ(spline.knots().size(), knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    EXPECT_NEAR(spline.knots()[i], knots[i], 1e-3) << i;
  }
  const double lengths[] = {187.7, 53.3, 98.3, 156.0, 55.1};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(spline.segmentLength(i), lengths[i], 0.1) << i;
  }
  EXPECT_NEAR(spline.totalLength(), 550.4, 0.1);
}

TEST(LoopingSpline, InterpolatesItsControlPoints) {
  const LoopingSpline spline = baseGaitSpline();
  for (int i = 0; i < spline.pointCount(); ++i) {
    EXPECT_LT((spline.positionAtParameter(spline.knots()[i]) - spline.points()[i]).norm(), 1e-9);
  }
  // Closed: the end of the last segment is the first point.
  EXPECT_LT((spline.positionAtParameter(4.9999999) - spline.points()[0]).norm(), 1e-4);
}

TEST(LoopingSpline, StanceSegmentDipsBelowTheGround) {
  const LoopingSpline spline = baseGaitSpline();
  double lowest = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    lowest = std::min(lowest, spline.positionAtParameter(spline.knots()[1] * i / 1000.0).z());
  }
  EXPECT_NEAR(lowest, -11.3, 0.1);
}

TEST(LoopingSpline, ArcLengthInversionIsConsistent) {
  const LoopingSpline spline = baseGaitSpline();
  // Walking the loop in equal arc-length steps: neighbouring points are about one step apart.
  const int n = 2000;
  const double step = spline.totalLength() / n;
  Eigen::Vector3d previous = spline.positionAtArcLength(0.0);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d p = spline.positionAtArcLength(i * step);
    EXPECT_NEAR((p - previous).norm(), step, 1e-3 * step) << i;
    previous = p;
  }
  // Segment boundaries map to knots.
  double s = 0.0;
  for (int i = 0; i < spline.pointCount(); ++i) {
    EXPECT_NEAR(spline.parameterAtArcLength(s), spline.knots()[i], 1e-9);
    s += spline.segmentLength(i);
  }
  // Arc lengths wrap around.
  EXPECT_NEAR(spline.parameterAtArcLength(spline.totalLength() + 10.0),
              spline.parameterAtArcLength(10.0), 1e-12);
}

TEST(LoopingSpline, DegenerateControlPointsStayFinite) {
  HighLevelGait flat;
  flat.step_length_mm = 0;
  flat.step_height_mm = 0;
  flat.step_smoothing_mm = 0;
  const LoopingSpline spline(highLevelControlPoints(flat));
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(spline.positionAtArcLength(i * 0.1).allFinite());
    EXPECT_TRUE(spline.positionAtParameter(i * 0.05).allFinite());
  }
}

}  // namespace
}  // namespace dyret
