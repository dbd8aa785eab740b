#pragma once

// Plain data for the Qwt plots. Kept to C++17 on purpose: Qwt 6.1's headers do not compile as
// C++20, so the one file that includes them (pareto_plot.cpp) is built as C++17 and sees only
// this header, not the engine's.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dyret {

struct PlotPoint {
  std::int64_t id{0};
  int generation{0};
  std::vector<double> values;  ///< objective values
};

/// A point the real robot cannot follow (a joint faster than its servo), and why.
struct PlotFlag {
  std::int64_t id{0};
  std::string reason;
};

/// How far apart the two physics engines walked an individual (relative speed difference).
struct PlotDisagreement {
  std::int64_t id{0};
  double disagreement{0.0};
  bool operator==(const PlotDisagreement& other) const {
    return id == other.id && disagreement == other.disagreement;
  }
};

struct PlotData {
  std::vector<std::string> objective_names;
  std::vector<std::string> objective_titles;  ///< with units, for the axes
  std::vector<PlotPoint> evaluations;
  std::vector<PlotPoint> population;                   ///< the last population
  std::vector<PlotPoint> front;                        ///< the front of all evaluations
  std::vector<std::pair<double, double>> hypervolume;  ///< (evaluations, hypervolume)
  /// Gene values of each generation's surviving population (in the genes' units where
  /// genes_in_units says so, else in [0, 1]), the genes' names and axis titles.
  std::vector<std::vector<std::vector<double>>> population_genes;
  std::vector<std::string> gene_names;
  std::vector<std::string> gene_titles;
  std::vector<bool> genes_in_units;
  /// Front points the robot cannot follow.
  std::vector<PlotFlag> unfollowable;
  /// Individuals the run knows the engines' disagreement of (a transfer check or the objective).
  std::vector<PlotDisagreement> disagreement;
  int last_generation{0};  ///< 0-based as stored; shown from 1 (generation 1 is the first)
  int generations_done{0};
  int generations_planned{0};
};

}  // namespace dyret
