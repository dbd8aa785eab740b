#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/gait/gait_params.h"

namespace dyret {

/// One number of a gait as files, forms and sliders see it: its file key (with the component
/// for a point), label, unit and the range the controller accepts. The ranges span the
/// evolution ranges of the thesis and the hand-designed gaits it used.
struct GaitField {
  std::string_view key;    ///< file key, e.g. "step_length_mm" or "air1_mm"
  int component;           ///< -1 for a scalar, 0/1/2 for x/y/z of a point
  std::string_view label;  ///< e.g. "Step length", "Air point 1 y"
  std::string_view unit;   ///< "mm", "Hz", "periods", "" (fraction)
  double min;
  double max;
  std::string_view meaning{};  ///< one line for a tooltip: what the parameter does

  /// "step_length_mm", "air1_mm[1]".
  std::string path() const;
};

/// The fields of a controller ("high_level" or "variable_complexity"), in file order.
const std::vector<GaitField>& gaitFields(std::string_view controller);
const std::vector<GaitField>& gaitFields(const GaitParams& gait);

double gaitFieldValue(const GaitParams& gait, std::size_t field_index);
void setGaitFieldValue(GaitParams& gait, std::size_t field_index, double value);

}  // namespace dyret
