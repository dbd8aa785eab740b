#pragma once

#include "engine/evo/run_report.h"
#include "widgets/plot_data.h"

namespace dyret {

/// What the Pareto and hypervolume plots show of a run report.
PlotData plotDataFromReport(const RunReport& report);

}  // namespace dyret
