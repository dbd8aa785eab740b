#include "engine/stats/discriminant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dyret {
namespace {

/// Samples of (x, y, c): x differs by `shift` between the groups, y is noise, c is constant.
DiscriminantInput twoGroups(double shift, int n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  DiscriminantInput input{{"x", "y", "c"}, {}, {}};
  for (int i = 0; i < n; ++i) {
    input.a.push_back({shift + noise(random), noise(random), 3.0});
    input.b.push_back({noise(random), noise(random), 3.0});
  }
  return input;
}

TEST(FisherDiscriminant, FindsTheVariableThatSeparatesTheGroups) {
  const DiscriminantResult d = fisherDiscriminant(twoGroups(4.0, 20, 1));
  ASSERT_TRUE(d.defined);
  ASSERT_EQ(d.names, (std::vector<std::string>{"x", "y"}));  // the constant is left out
  EXPECT_GT(std::abs(d.weights[0]), 0.9);
  EXPECT_GT(d.weights[0], 0.0);  // group A's side is positive
  EXPECT_NEAR(std::hypot(d.weights[0], d.weights[1]), 1.0, 1e-12);
  EXPECT_GE(d.leave_one_out_accuracy, 0.95);
  EXPECT_LT(d.test.p_value, 1e-6);
  EXPECT_GT(d.cliffs_delta, 0.9);
  EXPECT_EQ(d.a.size(), 20U);
}

TEST(FisherDiscriminant, GroupsFromOneDistributionAreNotSeparatedLeaveOneOut) {
  double accuracy = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    accuracy += fisherDiscriminant(twoGroups(0.0, 12, seed)).leave_one_out_accuracy;
  }
  // The projections of the fitted samples always look apart; leave-one-out does not.
  EXPECT_LT(accuracy / 20.0, 0.65);
}

TEST(FisherDiscriminant, MoreVariablesThanSamplesStillGiveAnAxis) {
  DiscriminantInput input{{}, {}, {}};
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int j = 0; j < 10; ++j) {
    input.names.push_back("g" + std::to_string(j));
  }
  for (int i = 0; i < 4; ++i) {
    std::vector<double> a(10);
    std::vector<double> b(10);
    for (int j = 0; j < 10; ++j) {
      a[j] = noise(random) + (j == 0 ? 5.0 : 0.0);
      b[j] = noise(random);
    }
    input.a.push_back(a);
    input.b.push_back(b);
  }
  const DiscriminantResult d = fisherDiscriminant(input);
  ASSERT_TRUE(d.defined);
  for (double w : d.weights) {
    EXPECT_TRUE(std::isfinite(w));
  }
}

TEST(FisherDiscriminant, IsUndefinedWithoutVariationOrSamples) {
  DiscriminantInput constant{{"c"}, {{1.0}, {1.0}}, {{1.0}, {1.0}}};
  EXPECT_FALSE(fisherDiscriminant(constant).defined);
  DiscriminantInput one{{"x"}, {{1.0}}, {{2.0}, {3.0}}};
  EXPECT_FALSE(fisherDiscriminant(one).defined);
}

}  // namespace
}  // namespace dyret
