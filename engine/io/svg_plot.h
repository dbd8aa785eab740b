#pragma once

#include <string>
#include <vector>

#include "engine/evo/run_report.h"

namespace dyret {

/// A run drawn as SVG (no display needed): left, the first two objectives of every evaluation
/// (grey), the last population (blue) and the front of all evaluations (red); right, the
/// archive's hypervolume over evaluations.
std::string runPlotSvg(const RunReport& report);

/// One series of a line plot: points (x, y), and when `lo`/`hi` are given (same length) a band
/// drawn under the line (e.g. the interquartile range).
struct PlotSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> lo;
  std::vector<double> hi;
};

struct LinePlot {
  std::string title;
  std::string x_label;  ///< with its unit: "evaluations", "complexity (0..1)"
  std::string y_label;
  std::vector<PlotSeries> series;
  bool markers_only{false};               ///< points without lines (a strip plot)
  std::vector<std::string> y_tick_names;  ///< names instead of numbers at y = 0, 1, ...
  std::vector<std::string> x_tick_names;  ///< names instead of numbers at x = 0, 1, ...
};

/// A titled plot with labelled axes, one colour and a legend entry per series.
std::string linePlotSvg(const LinePlot& plot);

}  // namespace dyret
