#include "engine/stats/nonparametric.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

// Hand-worked: a = {1, 2, 3}, b = {4, 5, 6}. U1 = 0; of the C(6, 3) = 20 equally likely rank
// sets one gives U = 0, so the two-sided exact p = 2/20 = 0.1.
TEST(MannWhitney, ExactSmallSample) {
  const auto r = mannWhitneyU({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u1, 0.0);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
  // a = {1, 3, 5}, b = {2, 4, 6}: U1 = 0 + 1 + 2 = 3, P(U <= 3) = 7/20, p = 0.7.
  const auto s = mannWhitneyU({1, 3, 5}, {2, 4, 6});
  EXPECT_DOUBLE_EQ(s.u1, 3.0);
  EXPECT_NEAR(s.p_value, 0.7, 1e-12);
  // Four against four, fully separated: 2 / C(8, 4) = 2/70.
  EXPECT_NEAR(mannWhitneyU({5, 6, 7, 8}, {1, 2, 3, 4}).p_value, 2.0 / 70.0, 1e-12);
}

// With ties: a = {1, 2, 2}, b = {2, 3, 4}. Midranks 1, 3, 3 | 3, 5, 6: R1 = 7, U1 = 1.
// sd^2 = 9/12 (7 - (27 - 3) / 30) = 4.65; z = (|1 - 4.5| - 0.5) / sqrt(4.65) = 1.3912;
// p = 2 (1 - Phi(1.3912)) = 0.1642.
TEST(MannWhitney, NormalApproximationWithTies) {
  const auto r = mannWhitneyU({1, 2, 2}, {2, 3, 4});
  EXPECT_DOUBLE_EQ(r.u1, 1.0);
  EXPECT_FALSE(r.exact);
  EXPECT_NEAR(r.p_value, 0.1642, 1e-3);
}

// Holm: p = {0.01, 0.04, 0.03} -> sorted 0.01 (x3), 0.03 (x2), 0.04 (x1) = 0.03, 0.06, 0.06.
TEST(Holm, StepDownAdjustment) {
  const auto adjusted = holmAdjust({0.01, 0.04, 0.03});
  EXPECT_NEAR(adjusted[0], 0.03, 1e-12);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-12);
  EXPECT_NEAR(holmAdjust({0.5, 0.9})[1], 1.0, 1e-12);
}

// Cliff's delta: a = {1, 2, 3}, b = {2, 2, 4}: greater 1 (3 > 2, 3 > 2 -> 2), less: 1<2,1<2,1<4,
// 2<4, 3<4 -> 5; pairs with 2 = 2 tie twice. (2 - 5) / 9 = -1/3.
TEST(CliffsDelta, HandWorked) {
  EXPECT_NEAR(cliffsDelta({1, 2, 3}, {2, 2, 4}), -1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(cliffsDelta({5, 6}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(cliffsDelta({1, 2}, {1, 2}), 0.0);
}

TEST(Summary, MeanSdMedian) {
  const auto s = summarize({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.sd, 1.2909944487358056, 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
}

}  // namespace
}  // namespace dyret
