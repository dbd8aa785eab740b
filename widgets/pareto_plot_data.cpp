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
  }
  data.generations_done = static_cast<int>(report.generations.size());
  data.generations_planned = report.generations_planned;
  return data;
}

}  // namespace dyret
