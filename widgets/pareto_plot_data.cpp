#include "widgets/pareto_plot_data.h"

namespace dyret {

namespace {

bool endsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

/// "femur_extension_mm" -> "femur extension (mm)"; `in_units` false: "(gene, 0-1)".
std::string geneTitle(const std::string& name, bool in_units) {
  std::string base = name;
  std::string unit;
  for (const auto& [suffix, shown] :
       {std::pair<std::string, std::string>{"_mm", "mm"}, {"_hz", "Hz"}}) {
    if (endsWith(base, suffix)) {
      base.resize(base.size() - suffix.size());
      unit = shown;
    }
  }
  if (base == "wag_phase")
    unit = "periods";
  if (base == "lift_duration")
    unit = "of the period";
  for (char& c : base) {
    if (c == '_')
      c = ' ';
  }
  if (!in_units)
    return base + " (gene, 0-1)";
  return unit.empty() ? base : base + " (" + unit + ")";
}

}  // namespace

std::string objectiveTitle(const std::string& name) {
  if (name == "speed")
    return "speed (m/min)";
  if (name == "stability")
    return "stability";
  if (name == "cost_of_transport")
    return "cost of transport (E / m g d)";
  if (name == "engine_disagreement")
    return "engine disagreement (relative speed)";
  return name;
}

PlotData plotDataFromReport(const RunReport& report, const GeneValues& gene_values) {
  PlotData data;
  for (const auto& o : report.objectives) {
    data.objective_names.push_back(o.name);
    data.objective_titles.push_back(objectiveTitle(o.name));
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
  data.gene_names = report.gene_names;
  if (data.gene_names.empty() && !report.evaluations.empty()) {
    for (std::size_t i = 0; i < report.evaluations.front().genes.size(); ++i) {
      data.gene_names.push_back("x" + std::to_string(i + 1));
    }
  }
  // A gene is shown in its unit when every decoded value has one.
  std::vector<bool> in_units(data.gene_names.size(), bool(gene_values));
  for (const auto& g : report.generations) {
    data.hypervolume.emplace_back(double(g.evaluations), g.hypervolume);
    std::vector<std::vector<double>> genes;
    for (const auto& ind : g.population) {
      std::vector<double> shown = ind.genes;
      if (gene_values) {
        const auto values = gene_values(ind.genes);
        for (std::size_t i = 0; i < shown.size() && i < values.size(); ++i) {
          if (values[i])
            shown[i] = *values[i];
          else if (i < in_units.size())
            in_units[i] = false;
        }
      }
      genes.push_back(std::move(shown));
    }
    data.population_genes.push_back(std::move(genes));
  }
  // Genes without a unit of their own were left in [0, 1]; undo any decoded ones of theirs.
  if (gene_values) {
    for (std::size_t gi = 0; gi < report.generations.size(); ++gi) {
      const auto& population = report.generations[gi].population;
      for (std::size_t m = 0; m < population.size(); ++m) {
        for (std::size_t i = 0; i < in_units.size(); ++i) {
          if (!in_units[i] && i < population[m].genes.size())
            data.population_genes[gi][m][i] = population[m].genes[i];
        }
      }
    }
  }
  for (std::size_t i = 0; i < data.gene_names.size(); ++i) {
    data.gene_titles.push_back(geneTitle(data.gene_names[i], in_units[i]));
  }
  data.genes_in_units = in_units;
  data.generations_done = static_cast<int>(report.generations.size());
  data.generations_planned = report.generations_planned;
  return data;
}

}  // namespace dyret
