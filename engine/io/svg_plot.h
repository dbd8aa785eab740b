#pragma once

#include <string>

#include "engine/evo/run_report.h"

namespace dyret {

/// A run drawn as SVG (no display needed): left, the first two objectives of every evaluation
/// (grey), the last population (blue) and the front of all evaluations (red); right, the
/// archive's hypervolume over evaluations.
std::string runPlotSvg(const RunReport& report);

}  // namespace dyret
