#include "engine/gait/complexity_map.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

using namespace complexity_ranges;

// dyret-facts 3.3: windows at complexity 0, 0.2 and 0.5.
TEST(ComplexityMap, WindowsOfTheParameterTable) {
  struct Case {
    const char* name;
    ComplexityRange range;
    double c0_lo, c0_hi, c2_lo, c2_hi, c5_lo, c5_hi;
  };
  const Case cases[] = {
      {"lift duration", kLiftDuration, 0.15, 0.20, 0.13, 0.20, 0.10, 0.20},
      {"wag phase", kWagPhase, -0.1, 0.1, -0.394, 0.394, -0.835, 0.835},
      {"wag amplitude", kWagAmplitude, 0, 5, 0, 14, 0, 27.5},
      {"ground front", kGroundFrontY, 25, 75, 0, 100, -37.5, 137.5},
      {"ground back", kGroundBackY, -125, -75, -150, -50, -150, 25},
      {"air x", kAirX, 0, 0, -5, 5, -12.5, 12.5},
      {"air 1 y", kAir1Y, 50, 100, 25, 125, -25, 150},
      {"air 1 z", kAir1Z, 25, 35, 19, 41, 10, 50},
      {"air 2 y", kAir2Y, 0, 0, -30, 30, -75, 75},
      {"air 2 z", kAir2Z, 45, 55, 39, 61, 30, 70},
      {"air 3 y", kAir3Y, -100, -50, -125, -25, -150, 25},
      {"air 3 z", kAir3Z, 25, 35, 19, 41, 10, 50},
  };
  for (const auto& c : cases) {
    const auto w0 = complexityWindow(c.range, 0.0);
    const auto w2 = complexityWindow(c.range, 0.2);
    const auto w5 = complexityWindow(c.range, 0.5);
    EXPECT_NEAR(w0.lo, c.c0_lo, 1e-3) << c.name;
    EXPECT_NEAR(w0.hi, c.c0_hi, 1e-3) << c.name;
    EXPECT_NEAR(w2.lo, c.c2_lo, 1e-3) << c.name;
    EXPECT_NEAR(w2.hi, c.c2_hi, 1e-3) << c.name;
    EXPECT_NEAR(w5.lo, c.c5_lo, 1e-3) << c.name;
    EXPECT_NEAR(w5.hi, c.c5_hi, 1e-3) << c.name;
    const auto w1 = complexityWindow(c.range, 1.0);
    EXPECT_NEAR(w1.lo, c.range.min, 1e-12) << c.name;
    EXPECT_NEAR(w1.hi, c.range.max, 1e-12) << c.name;
  }
}

TEST(ComplexityMap, DecodesGenesInsideTheWindow) {
  EXPECT_NEAR(decodeWithComplexity(kGroundFrontY, 0.0, 0.0), 25.0, 1e-12);
  EXPECT_NEAR(decodeWithComplexity(kGroundFrontY, 0.0, 1.0), 75.0, 1e-12);
  EXPECT_NEAR(decodeWithComplexity(kGroundFrontY, 0.0, 0.5), 50.0, 1e-12);
  EXPECT_NEAR(decodeWithComplexity(kAir1Z, 1.0, 0.5), 45.0, 1e-12);
}

}  // namespace
}  // namespace dyret
