#include "engine/evo/objectives_space.h"

#include <gtest/gtest.h>

#include <random>

namespace dyret {
namespace {

TEST(ObjectivesSpace, DominanceAndFronts) {
  EXPECT_TRUE(dominates({2, 2}, {1, 2}));
  EXPECT_FALSE(dominates({2, 2}, {2, 2}));
  EXPECT_FALSE(dominates({3, 1}, {1, 3}));
  const std::vector<std::vector<double>> points = {{1, 5}, {2, 4}, {3, 3}, {1, 1}, {2, 2}, {0, 0}};
  const auto fronts = nonDominatedFronts(points);
  ASSERT_EQ(fronts.size(), 4U);
  EXPECT_EQ(fronts[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(fronts[1], (std::vector<int>{4}));
  EXPECT_EQ(fronts[2], (std::vector<int>{3}));
  EXPECT_EQ(toMaximised({1, 2}, {{"a", true}, {"b", false}}), (std::vector<double>{1, -2}));
}

TEST(ObjectivesSpace, CrowdingDistance) {
  const std::vector<std::vector<double>> points = {{0, 4}, {1, 3}, {3, 1}, {4, 0}};
  const auto d = crowdingDistances(points, {0, 1, 2, 3});
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_TRUE(std::isinf(d[3]));
  // (3 - 0) / 4 in both objectives.
  EXPECT_DOUBLE_EQ(d[1], 1.5);
  EXPECT_DOUBLE_EQ(d[2], 1.5);
}

/// Hypervolume by inclusion-exclusion over the union of boxes [ref, p]: exact, for small sets.
double bruteForceHypervolume(const std::vector<std::vector<double>>& points,
                             const std::vector<double>& ref) {
  const std::size_t n = points.size();
  double total = 0.0;
  for (std::size_t mask = 1; mask < (1U << n); ++mask) {
    std::vector<double> corner(ref.size(), 1e300);
    int members = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (mask & (1U << i)) {
        ++members;
        for (std::size_t k = 0; k < ref.size(); ++k) {
          corner[k] = std::min(corner[k], points[i][k]);
        }
      }
    }
    double volume = 1.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      volume *= std::max(0.0, corner[k] - ref[k]);
    }
    total += (members % 2 == 1 ? 1.0 : -1.0) * volume;
  }
  return total;
}

TEST(Hypervolume, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t d : {2U, 3U}) {
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<std::vector<double>> points(1 + rng() % 9);
      for (auto& p : points) {
        p.resize(d);
        for (double& v : p) {
          v = u(rng);
        }
      }
      const std::vector<double> ref(d, -0.8);
      EXPECT_NEAR(hypervolume(points, ref), bruteForceHypervolume(points, ref), 1e-12)
          << d << " " << trial;
    }
  }
  EXPECT_DOUBLE_EQ(hypervolume({{2.0}}, {0.5}), 1.5);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0}}, {1, 1}), 0.0);
  // The thesis' reference: stability -1, speed 0 m/min.
  EXPECT_DOUBLE_EQ(hypervolume({{5.0, -0.2}}, {0.0, -1.0}), 5.0 * 0.8);
}

}  // namespace
}  // namespace dyret
