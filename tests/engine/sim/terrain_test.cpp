#include "engine/sim/terrain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dyret {
namespace {

TEST(Heightfield, HasTheRequestedRoughnessAndDependsOnlyOnTheSeed) {
  const Heightfield a = makeHeightfield(4.0, 0.02, 0.01, 0.1, 7);
  const Heightfield b = makeHeightfield(4.0, 0.02, 0.01, 0.1, 7);
  const Heightfield c = makeHeightfield(4.0, 0.02, 0.01, 0.1, 8);
  EXPECT_EQ(a.heights_m, b.heights_m);
  EXPECT_NE(a.heights_m, c.heights_m);
  EXPECT_EQ(a.samples_per_side, 201);
  double sum = 0.0, sum_sq = 0.0;
  for (float h : a.heights_m) {
    sum += h;
    sum_sq += double(h) * h;
  }
  const double n = static_cast<double>(a.heights_m.size());
  EXPECT_NEAR(sum / n, 0.0, 1e-6);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 1e-4);
}

}  // namespace
}  // namespace dyret
