#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/evo/run_report.h"
#include "widgets/plot_data.h"

namespace dyret {

/// A run's genes in their own units (DyretGenome::geneValues); nullopt where a gene has none.
using GeneValues = std::function<std::vector<std::optional<double>>(const std::vector<double>&)>;

/// An axis title with its unit for an objective name ("speed" -> "speed (m/min)").
std::string objectiveTitle(const std::string& name);

/// What the Pareto, hypervolume and gene plots show of a run report. With `gene_values` the gene
/// plot is in the genes' units (mm, Hz, ...), else in [0, 1]; a gene without a unit of its own
/// stays in [0, 1] and says so in its title.
PlotData plotDataFromReport(const RunReport& report, const GeneValues& gene_values = {});

}  // namespace dyret
