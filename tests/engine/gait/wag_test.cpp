#include "engine/gait/wag.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

// dyret-facts 2.6: Ax = 15, Ay = 10, wag phase 0.
TEST(Wag, ReferenceValues) {
  const WagParams wag{0.0, 15.0, 10.0};
  const struct {
    double t, x, y;
  } cases[] = {
      {0.0, -6.921, 4.937}, {0.25, 7.406, -4.937}, {0.5, 6.921, 4.937}, {0.75, -7.406, -4.937}};
  for (const auto& c : cases) {
    const Eigen::Vector2d w = wagOffset(wag, c.t);
    EXPECT_NEAR(w.x(), c.x, 1e-3) << c.t;
    EXPECT_NEAR(w.y(), c.y, 1e-3) << c.t;
  }
}

TEST(Wag, IsPeriodicAndNegatedInReverse) {
  const WagParams wag{0.1, 20.0, 30.0};
  for (double t = 0; t < 1; t += 0.07) {
    EXPECT_LT((wagOffset(wag, t) - wagOffset(wag, t + 3)).norm(), 1e-9);
    EXPECT_LT((wagOffset(wag, t) + wagOffset(wag, t, true)).norm(), 1e-12);
    EXPECT_LE(std::abs(wagOffset(wag, t).x()), 10.0);
    EXPECT_LE(std::abs(wagOffset(wag, t).y()), 15.0);
  }
  EXPECT_EQ(wagOffset(WagParams{}, 0.3), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace dyret
