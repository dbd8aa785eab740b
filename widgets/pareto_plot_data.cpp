#include "widgets/pareto_plot_data.h"

namespace dyret {

PlotData plotDataFromReport(const RunReport& report) {
  PlotData data;
  for (const auto& o : report.objectives) {
    data.objective_names.push_back(o.name);
  }
  const auto point = [](const ReportIndividual& ind) {
    return PlotPoint{ind.id, ind.generation, ind.objectives};
  };
  for (const auto& e : report.evaluations) {
    data.evaluations.push_back(point(e));
  }
  if (!report.generations.empty()) {
    for (const auto& ind : report.generations.back().population) {
      data.population.push_back(point(ind));
    }
    data.last_generation = report.generations.back().index;
  }
  for (const auto& ind : report.front) {
    data.front.push_back(point(ind));
  }
  for (const auto& g : report.generations) {
    data.hypervolume.emplace_back(double(g.evaluations), g.hypervolume);
    std::vector<std::vector<double>> genes;
    for (const auto& ind : g.population) {
      genes.push_back(ind.genes);
    }
    data.population_genes.push_back(std::move(genes));
  }
  data.gene_names = report.gene_names;
  if (data.gene_names.empty() && !report.evaluations.empty()) {
    for (std::size_t i = 0; i < report.evaluations.front().genes.size(); ++i) {
      data.gene_names.push_back("x" + std::to_string(i + 1));
    }
  }
  data.generations_done = static_cast<int>(report.generations.size());
  data.generations_planned = report.generations_planned;
  return data;
}

}  // namespace dyret
