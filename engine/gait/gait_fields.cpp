#include "engine/gait/gait_fields.h"

#include "engine/core/demand.h"

namespace dyret {

namespace {

constexpr double kHalfPi = 1.5707963267948966;

const std::vector<GaitField> kHighLevelFields = {
    {"step_length_mm", -1, "Step length", "mm", 0.0, 300.0,
     "How far a foot moves backwards on the ground in one period"},
    {"step_height_mm", -1, "Step height", "mm", 0.0, 100.0,
     "How high a foot is lifted in the swing"},
    {"step_smoothing_mm", -1, "Step smoothing", "mm", 0.0, 50.0,
     "How much the corners of the foot path are rounded"},
    {"frequency_hz", -1, "Frequency", "Hz", 0.05, 2.0, "Gait periods per second"},
    {"lift_duration", -1, "Lift duration", "", 0.05, 0.20,
     "The share of the period each foot is in the air"},
    {"wag_phase", -1, "Wag phase", "periods", -0.2, 0.2,
     "When the body sway peaks, as a share of the period"},
    {"wag_amplitude_x_mm", -1, "Wag amplitude x", "mm", 0.0, 100.0, "Sideways body sway"},
    {"wag_amplitude_y_mm", -1, "Wag amplitude y", "mm", 0.0, 100.0, "Forward-backward body sway"},
};

// The air points' heights are bounded for a file's sake only (400 mm): whether the legs reach
// them decides, not a cap (the P6 terrain gaits put air points at 133 mm).
const std::vector<GaitField> kVariableComplexityFields = {
    {"ground_front_y_mm", -1, "Ground front y", "mm", -150.0, 150.0,
     "Where a foot touches down (forward of the hip is positive)"},
    {"ground_back_y_mm", -1, "Ground back y", "mm", -150.0, 150.0, "Where a foot lifts off"},
    {"air1_mm", 0, "Air point 1 x", "mm", -25.0, 25.0,
     "Air point 1 of the swing: sideways position"},
    {"air1_mm", 1, "Air point 1 y", "mm", -150.0, 150.0,
     "Air point 1 of the swing: forward position"},
    {"air1_mm", 2, "Air point 1 z", "mm", 0.0, 400.0,
     "Air point 1 of the swing: height above the ground"},
    {"air2_mm", 0, "Air point 2 x", "mm", -25.0, 25.0,
     "Air point 2 of the swing: sideways position"},
    {"air2_mm", 1, "Air point 2 y", "mm", -150.0, 150.0,
     "Air point 2 of the swing: forward position"},
    {"air2_mm", 2, "Air point 2 z", "mm", 0.0, 400.0,
     "Air point 2 of the swing: height above the ground"},
    {"air3_mm", 0, "Air point 3 x", "mm", -25.0, 25.0,
     "Air point 3 of the swing: sideways position"},
    {"air3_mm", 1, "Air point 3 y", "mm", -150.0, 150.0,
     "Air point 3 of the swing: forward position"},
    {"air3_mm", 2, "Air point 3 z", "mm", 0.0, 400.0,
     "Air point 3 of the swing: height above the ground"},
    {"lift_duration", -1, "Lift duration", "", 0.05, 0.20,
     "The share of the period each foot is in the air"},
    {"frequency_hz", -1, "Frequency", "Hz", 0.05, 1.5, "Gait periods per second"},
    {"wag_phase", -1, "Wag phase", "periods", -kHalfPi, kHalfPi,
     "When the body sway peaks, as a share of the period"},
    {"wag_amplitude_x_mm", -1, "Wag amplitude x", "mm", 0.0, 100.0, "Sideways body sway"},
    {"wag_amplitude_y_mm", -1, "Wag amplitude y", "mm", 0.0, 100.0, "Forward-backward body sway"},
    {"spline_scaling", -1, "Spline scaling", "", 0.5, 2.0, "Scales the whole foot path"},
};

double* highLevelMember(HighLevelGait& g, std::size_t i) {
  double* members[] = {&g.step_length_mm,     &g.step_height_mm,    &g.step_smoothing_mm,
                       &g.frequency_hz,       &g.lift_duration,     &g.wag_phase,
                       &g.wag_amplitude_x_mm, &g.wag_amplitude_y_mm};
  DYRET_DEMAND(i < std::size(members));
  return members[i];
}

double* variableComplexityMember(VariableComplexityGait& g, std::size_t i) {
  double* members[] = {&g.ground_front_y_mm,  &g.ground_back_y_mm, &g.air1_mm.x(),
                       &g.air1_mm.y(),        &g.air1_mm.z(),      &g.air2_mm.x(),
                       &g.air2_mm.y(),        &g.air2_mm.z(),      &g.air3_mm.x(),
                       &g.air3_mm.y(),        &g.air3_mm.z(),      &g.lift_duration,
                       &g.frequency_hz,       &g.wag_phase,        &g.wag_amplitude_x_mm,
                       &g.wag_amplitude_y_mm, &g.spline_scaling};
  DYRET_DEMAND(i < std::size(members));
  return members[i];
}

}  // namespace

std::string GaitField::path() const {
  std::string text(key);
  if (component >= 0) {
    text += "[" + std::to_string(component) + "]";
  }
  return text;
}

const std::vector<GaitField>& gaitFields(std::string_view controller) {
  return controller == "high_level" ? kHighLevelFields : kVariableComplexityFields;
}

const std::vector<GaitField>& gaitFields(const GaitParams& gait) {
  return gaitFields(controllerName(gait));
}

double gaitFieldValue(const GaitParams& gait, std::size_t field_index) {
  GaitParams copy = gait;
  if (auto* high = std::get_if<HighLevelGait>(&copy)) {
    return *highLevelMember(*high, field_index);
  }
  return *variableComplexityMember(std::get<VariableComplexityGait>(copy), field_index);
}

void setGaitFieldValue(GaitParams& gait, std::size_t field_index, double value) {
  if (auto* high = std::get_if<HighLevelGait>(&gait)) {
    *highLevelMember(*high, field_index) = value;
  } else {
    *variableComplexityMember(std::get<VariableComplexityGait>(gait), field_index) = value;
  }
}

}  // namespace dyret
