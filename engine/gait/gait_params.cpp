#include "engine/gait/gait_params.h"

#include <cmath>

namespace dyret {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

std::string_view controllerName(const GaitParams& gait) {
  return std::holds_alternative<HighLevelGait>(gait) ? "high_level" : "variable_complexity";
}

double frequencyHz(const GaitParams& gait) {
  return std::visit([](const auto& g) { return g.frequency_hz; }, gait);
}

double liftDuration(const GaitParams& gait) {
  return std::visit([](const auto& g) { return g.lift_duration; }, gait);
}

WagParams wagParams(const GaitParams& gait) {
  return std::visit(
      [](const auto& g) {
        return WagParams{g.wag_phase, g.wag_amplitude_x_mm, g.wag_amplitude_y_mm};
      },
      gait);
}

double stepLengthMm(const GaitParams& gait) {
  return std::visit(Overloaded{[](const HighLevelGait& g) { return g.step_length_mm; },
                               [](const VariableComplexityGait& g) {
                                 return std::abs(g.ground_front_y_mm - g.ground_back_y_mm) *
                                        g.spline_scaling;
                               }},
                    gait);
}

double theoreticalSpeedMPerMin(const GaitParams& gait) {
  // mm per period x periods per second -> mm/s -> m/min.
  return stepLengthMm(gait) * frequencyHz(gait) * 60.0 / 1000.0;
}

}  // namespace dyret
