// engine/evo: genomes and their decoding to gait + morphology, test problems, NSGA-II as
// ask/tell, the thesis' operators and more, hypervolume, evaluation ordering and the run loop.
// Depends on core/ .. eval/ and Eigen; no SQLite (store/ does that).
#pragma once

#include <string>
#include <vector>

namespace dyret {

/// One objective of a run: its name and whether larger is better.
struct ObjectiveSpec {
  std::string name;
  bool maximise{true};
  bool operator==(const ObjectiveSpec&) const = default;
};

/// Objective values turned so that larger is always better (minimised ones negated).
std::vector<double> toMaximised(const std::vector<double>& values,
                                const std::vector<ObjectiveSpec>& specs);

/// True when a (maximised) is at least as good as b everywhere and better somewhere.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

/// Fronts of fast non-dominated sorting (indices into `points`), best first; points maximised.
std::vector<std::vector<int>> nonDominatedFronts(const std::vector<std::vector<double>>& points);

/// Crowding distance of each member of one front (infinite at the extremes).
std::vector<double> crowdingDistances(const std::vector<std::vector<double>>& points,
                                      const std::vector<int>& front);

/// Exact hypervolume of maximised points against a reference that every counted point must
/// dominate, for 1, 2 or 3 objectives (points not dominating the reference add nothing).
double hypervolume(const std::vector<std::vector<double>>& points,
                   const std::vector<double>& reference);

}  // namespace dyret
