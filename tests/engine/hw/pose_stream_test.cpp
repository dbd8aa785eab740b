#include "engine/hw/pose_stream.h"

#include <gtest/gtest.h>

namespace dyret::hw {
namespace {

TEST(PoseStream, LinesSplitAnywhereAndBadLinesCounted) {
  PoseLineParser parser;
  parser.feed("# bridge v1\npose 0.5 0.01 0.2");
  EXPECT_FALSE(parser.next().has_value());
  parser.feed("5 0.3 0.1\r\npose x 1 2 3 4\npose 1 2 3\npose 1 2 3 4 5 6\npose 1 0 nan 0 0\n");
  const auto p = parser.next();
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->time_s, 0.5);
  EXPECT_DOUBLE_EQ(p->y_m, 0.25);
  EXPECT_DOUBLE_EQ(p->yaw_rad, 0.1);
  EXPECT_FALSE(parser.next().has_value());
  EXPECT_EQ(parser.badLines(), 4U);
}

TEST(PoseStream, TheEmulatorsLinesParse) {
  PoseLineParser parser;
  parser.feed(poseLine({1.25, -0.5, 1.5, 0.3, -0.2}));
  const auto p = parser.next();
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x_m, -0.5);
  EXPECT_DOUBLE_EQ(p->y_m, 1.5);
}

}  // namespace
}  // namespace dyret::hw
