#pragma once

#include <array>

namespace dyret {

/// A parameter of the variable-complexity controller: full range, safe default (centre) and the
/// width of its window at complexity 0.
struct ComplexityRange {
  double min;
  double max;
  double centre;
  double min_range;
};

/// The allowed interval of a parameter at one complexity.
struct ComplexityWindow {
  double lo;
  double hi;
};

/// The window at complexity c in [0, 1]: width min_range + c (max - min - min_range) around the
/// centre, shifted (width kept) to stay inside [min, max].
ComplexityWindow complexityWindow(const ComplexityRange& range, double complexity);

/// Phenotype of a gene g in [0, 1]: lo + g (hi - lo) of the window at complexity c.
double decodeWithComplexity(const ComplexityRange& range, double complexity, double gene);

/// The complexity map of the variable-complexity controller (thesis P4, the robot's 2019 code).
namespace complexity_ranges {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr ComplexityRange kLiftDuration{0.05, 0.20, 0.175, 0.05};
inline constexpr ComplexityRange kWagPhase{-kPi / 2, kPi / 2, 0.0, 0.2};
inline constexpr ComplexityRange kWagAmplitude{0.0, 50.0, 0.0, 5.0};
inline constexpr ComplexityRange kGroundFrontY{-150.0, 150.0, 50.0, 50.0};
inline constexpr ComplexityRange kGroundBackY{-150.0, 150.0, -100.0, 50.0};
inline constexpr ComplexityRange kAirX{-25.0, 25.0, 0.0, 0.0};
inline constexpr ComplexityRange kAir1Y{-150.0, 150.0, 75.0, 50.0};
inline constexpr ComplexityRange kAir1Z{10.0, 80.0, 30.0, 10.0};
inline constexpr ComplexityRange kAir2Y{-150.0, 150.0, 0.0, 0.0};
inline constexpr ComplexityRange kAir2Z{10.0, 80.0, 50.0, 10.0};
inline constexpr ComplexityRange kAir3Y{-150.0, 150.0, -75.0, 50.0};
inline constexpr ComplexityRange kAir3Z{10.0, 80.0, 30.0, 10.0};
/// Frequency is not complexity-scaled: 0.25 + 0.75 g Hz.
inline constexpr double kFrequencyMinHz = 0.25;
inline constexpr double kFrequencyMaxHz = 1.0;
}  // namespace complexity_ranges

}  // namespace dyret
