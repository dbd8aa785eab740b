#include "engine/gait/conservative_individual.h"

#include <array>
#include <cmath>

namespace dyret {

namespace {

// Rows: femur 0, 12.5, 25, 37.5, 50 mm; columns: tibia 0, 20, 40, 60, 80 mm.
constexpr std::array<std::array<double, 5>, 5> kSplineScaling = {{
    {1.00, 1.03, 1.06, 1.09, 1.12},
    {1.03, 1.06, 1.09, 1.13, 1.16},
    {1.06, 1.09, 1.13, 1.16, 1.19},
    {1.09, 1.13, 1.16, 1.19, 1.22},
    {1.13, 1.16, 1.19, 1.22, 1.25},
}};

/// The grid index of a length on a grid of `spacing` (0..4), or -1 off it.
int gridIndex(double length_mm, double spacing_mm) {
  const double index = length_mm / spacing_mm;
  const double nearest = std::round(index);
  if (std::abs(index - nearest) > 1e-6 || nearest < 0 || nearest > 4) {
    return -1;
  }
  return static_cast<int>(nearest);
}

}  // namespace

VariableComplexityGait conservativeIndividual(double frequency_hz) {
  VariableComplexityGait g;
  g.ground_front_y_mm = 50.0;
  g.ground_back_y_mm = -80.0;
  g.air1_mm = {0.0, 50.0, 50.0};
  g.air2_mm = {0.0, -15.0, 100.0};
  g.air3_mm = {0.0, -80.0, 50.0};
  g.lift_duration = 0.15;
  g.frequency_hz = frequency_hz;
  g.wag_phase = 0.05;
  g.wag_amplitude_x_mm = 25.0;
  g.wag_amplitude_y_mm = 75.0;
  g.spline_scaling = 1.0;
  return g;
}

std::optional<double> conservativeSplineScaling(double femur_extension_mm,
                                                double tibia_extension_mm) {
  const int femur = gridIndex(femur_extension_mm, 12.5);
  const int tibia = gridIndex(tibia_extension_mm, 20.0);
  if (femur < 0 || tibia < 0) {
    return std::nullopt;
  }
  return kSplineScaling[static_cast<std::size_t>(femur)][static_cast<std::size_t>(tibia)];
}

VariableComplexityGait conservativeIndividualFor(double femur_extension_mm,
                                                 double tibia_extension_mm, double frequency_hz) {
  VariableComplexityGait g = conservativeIndividual(frequency_hz);
  const double extra_mm = (femur_extension_mm + tibia_extension_mm) / 150.0 * 38.0;
  g.air1_mm.z() += extra_mm / 2.0;
  g.air2_mm.z() += extra_mm;
  g.air3_mm.z() += extra_mm / 2.0;
  g.spline_scaling =
      conservativeSplineScaling(femur_extension_mm, tibia_extension_mm).value_or(1.0);
  return g;
}

}  // namespace dyret
