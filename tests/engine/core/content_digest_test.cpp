#include "engine/core/content_digest.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

// The published FNV-1a 64-bit test vectors, so a digest a run recorded stays comparable.
TEST(ContentDigest, IsFnv1a64AsSixteenHexDigits) {
  EXPECT_EQ(contentDigest(""), "cbf29ce484222325");
  EXPECT_EQ(contentDigest("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(contentDigest("foobar"), "85944171f73967e8");
  EXPECT_EQ(contentDigest(std::string_view("a\0b", 3)).size(), 16U);
  EXPECT_NE(contentDigest(std::string_view("a\0b", 3)), contentDigest("ab"));
}

}  // namespace
}  // namespace dyret
