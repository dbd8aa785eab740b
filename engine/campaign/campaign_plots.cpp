#include "engine/campaign/campaign_plots.h"

#include "engine/io/svg_plot.h"

namespace dyret {

namespace {

std::string hypervolumePlot(const CampaignReport& report) {
  LinePlot plot;
  plot.title = report.name + ": hypervolume over evaluations (median, interquartile band)";
  plot.x_label = "evaluations";
  plot.y_label = "hypervolume of all evaluations";
  for (const auto& group : report.groups) {
    PlotSeries s;
    s.name = group.name;
    for (std::size_t i = 0; i < group.hypervolume.evaluations.size(); ++i) {
      s.x.push_back(double(group.hypervolume.evaluations[i]));
      s.y.push_back(group.hypervolume.median[i]);
      s.lo.push_back(group.hypervolume.q25[i]);
      s.hi.push_back(group.hypervolume.q75[i]);
    }
    plot.series.push_back(std::move(s));
  }
  return linePlotSvg(plot);
}

std::string budgetPlot(const CampaignReport& report) {
  LinePlot plot;
  plot.title = report.name + ": median hypervolume per group at each budget";
  plot.x_label = "group";
  plot.y_label = "hypervolume (median, interquartile band)";
  for (const auto& group : report.groups) {
    plot.x_tick_names.push_back(group.name);
  }
  for (const auto& ranking : report.budgets) {
    PlotSeries s;
    s.name = std::to_string(ranking.budget) + " evaluations";
    for (std::size_t g = 0; g < report.groups.size(); ++g) {
      for (const auto& [name, q] : ranking.groups) {
        if (name == report.groups[g].name) {
          s.x.push_back(double(g));
          s.y.push_back(q.median);
          s.lo.push_back(q.q25);
          s.hi.push_back(q.q75);
        }
      }
    }
    plot.series.push_back(std::move(s));
  }
  return linePlotSvg(plot);
}

std::string discriminantPlot(const GroupComparison& comparison, const std::string& genes,
                             const DiscriminantResult& d) {
  LinePlot plot;
  plot.title = "Linear discriminant of " + (genes == "all" ? "all" : "the " + genes) +
               " genes (leave-one-out accuracy " +
               std::to_string(static_cast<int>(d.leave_one_out_accuracy * 100.0 + 0.5)) + " %)";
  plot.x_label = "projection on the discriminant axis (standardised genes)";
  plot.y_label = "group";
  plot.markers_only = true;
  plot.y_tick_names = {comparison.a, comparison.b};
  const auto strip = [](const std::string& name, const std::vector<double>& values, double row) {
    PlotSeries s;
    s.name = name;
    for (std::size_t i = 0; i < values.size(); ++i) {
      s.x.push_back(values[i]);
      s.y.push_back(row + 0.05 * double(int(i % 7) - 3));  // a fixed jitter: points stay apart
    }
    return s;
  };
  plot.series.push_back(strip(comparison.a, d.a, 0.0));
  plot.series.push_back(strip(comparison.b, d.b, 1.0));
  return linePlotSvg(plot);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> campaignPlotsSvg(const CampaignReport& report) {
  std::vector<std::pair<std::string, std::string>> plots;
  plots.emplace_back("hypervolume", hypervolumePlot(report));
  if (!report.budgets.empty()) {
    plots.emplace_back("budgets", budgetPlot(report));
  }
  for (std::size_t c = 0; c < report.comparisons.size(); ++c) {
    for (const auto& [genes, d] : report.comparisons[c].discriminants) {
      if (d.defined) {
        plots.emplace_back("discriminant-" + std::to_string(c + 1) + "-" + genes,
                           discriminantPlot(report.comparisons[c], genes, d));
      }
    }
  }
  return plots;
}

}  // namespace dyret
