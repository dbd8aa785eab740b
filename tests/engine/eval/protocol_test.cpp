#include "engine/eval/protocol.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(Protocol, PresetsOfTheThesis) {
  const auto p1 = *findProtocol("p1");
  EXPECT_DOUBLE_EQ(p1.distance_m, 1.0);
  EXPECT_DOUBLE_EQ(p1.timeout_s, 10.0);
  EXPECT_TRUE(p1.walk_back);
  const auto p3 = *findProtocol("p3");
  EXPECT_DOUBLE_EQ(p3.distance_m, 1.5);
  EXPECT_DOUBLE_EQ(p3.timeout_s, 15.0);
  EXPECT_TRUE(p3.walk_back);
  const auto p4 = *findProtocol("p4");
  EXPECT_FALSE(p4.walk_back);
  EXPECT_TRUE(p4.forward_axis_only);
  const auto final_protocol = *findProtocol("final");
  EXPECT_FALSE(final_protocol.walk_back);
  EXPECT_DOUBLE_EQ(final_protocol.distance_m, 1.5);
  EXPECT_FALSE(findProtocol("p9").has_value());
}

}  // namespace
}  // namespace dyret
