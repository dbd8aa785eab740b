#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/evo/objectives_space.h"

namespace dyret {

struct ReportIndividual {
  std::int64_t id{0};
  int generation{0};
  std::vector<double> objectives;
  std::vector<double> genes;
};

struct ReportGeneration {
  int index{0};
  std::int64_t evaluations{0};               ///< told evaluations when the generation completed
  double hypervolume{0.0};                   ///< of the archive of every evaluation so far
  std::vector<ReportIndividual> population;  ///< survivors after it
};

/// What a run found: per generation the archive hypervolume and the population, the front of all
/// evaluations, the best individual per objective.
struct RunReport {
  std::string path;
  std::string problem;
  std::vector<ObjectiveSpec> objectives;
  std::vector<double> reference;
  std::vector<std::string> gene_names;
  int generations_planned{0};
  bool finished{false};
  std::vector<ReportGeneration> generations;
  double final_hypervolume{0.0};
  std::vector<ReportIndividual> evaluations;  ///< every told evaluation
  std::vector<ReportIndividual> front;        ///< its non-dominated members
  std::vector<ReportIndividual> best;         ///< best per objective (same order)
  std::int64_t retries{0};
  std::int64_t discarded{0};
  std::int64_t scored_worst{0};
};

}  // namespace dyret
