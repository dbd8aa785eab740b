#include "engine/core/format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>

namespace dyret {
namespace {

TEST(FormatNumber, IsShortAndReadsBackExactly) {
  EXPECT_EQ(formatNumber(0.275), "0.275");
  EXPECT_EQ(formatNumber(185.0), "185");
  EXPECT_EQ(formatNumber(-0.5), "-0.5");
  EXPECT_EQ(formatNumber(-0.0), "0");  // limits print as [0, 25], not [-0, 25]
  EXPECT_EQ(formatFixed(-0.0001, 2), "0.00");
  EXPECT_EQ(formatFixed(-0.01, 2), "-0.01");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(-1e6, 1e6);
  for (int i = 0; i < 1000; ++i) {
    const double value = dist(rng);
    const std::string text = formatNumber(value);
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, value) << text;
  }
}

TEST(FormatNumber, NamesNonFiniteValues) {
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(INFINITY), "inf");
  EXPECT_EQ(formatFixed(1.23456, 2), "1.23");
}

}  // namespace
}  // namespace dyret
