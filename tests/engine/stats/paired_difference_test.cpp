// The paired difference: Student's t against its published table and its large-sample limit, an
// interval from a worked example, and the cases with nothing to estimate the interval from.
#include "engine/stats/paired_difference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace dyret {
namespace {

TEST(StudentT975, MatchesTheTableAndTendsToTheNormalQuantile) {
  EXPECT_DOUBLE_EQ(studentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(studentT975(9), 2.262);
  // Beyond the table, the expansion (published values: 2.021 at 40, 2.000 at 60, 1.980 at 120).
  EXPECT_NEAR(studentT975(31), 2.040, 1e-3);
  EXPECT_NEAR(studentT975(40), 2.021, 1e-3);
  EXPECT_NEAR(studentT975(60), 2.000, 1e-3);
  EXPECT_NEAR(studentT975(120), 1.980, 1e-3);
  EXPECT_NEAR(studentT975(100000), 1.95996, 1e-4);
  EXPECT_THROW(studentT975(0), std::invalid_argument);
}

TEST(PairedDifference, GivesTheMeanDifferenceAndItsInterval) {
  // Differences 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), standard error sqrt(0.5), t(4) = 2.776.
  const PairedDifference d = pairedDifference({11, 12, 13, 14, 15}, {10, 10, 10, 10, 10});
  EXPECT_EQ(d.n, 5);
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  ASSERT_TRUE(d.has_interval);
  EXPECT_NEAR(d.half_width_95, 2.776 * std::sqrt(0.5), 1e-12);
}

TEST(PairedDifference, PairsThatDifferAlikeHaveANarrowInterval) {
  // Far apart samples, but every seed moved by the same amount: the pairing sees it exactly.
  const PairedDifference d = pairedDifference({1.5, 3.5, 7.5}, {1, 3, 7});
  EXPECT_NEAR(d.mean, 0.5, 1e-12);
  EXPECT_NEAR(d.half_width_95, 0.0, 1e-12);
}

TEST(PairedDifference, OnePairHasNoIntervalAndMismatchedSamplesAreRefused) {
  const PairedDifference one = pairedDifference({2.0}, {1.5});
  EXPECT_DOUBLE_EQ(one.mean, 0.5);
  EXPECT_FALSE(one.has_interval);
  EXPECT_THROW(pairedDifference({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(pairedDifference({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace dyret
