#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/campaign/campaign_folder.h"
#include "engine/campaign/campaign_reevaluation.h"
#include "engine/stats/discriminant.h"
#include "engine/store/run_comparison.h"

namespace dyret {

/// A group's hypervolume over evaluations: at each evaluation count where one of its runs
/// completed a generation, the median and quartiles over its runs (each run's value is that of
/// its last generation at or before the count; runs that have not got so far are left out).
struct HypervolumeBand {
  std::vector<std::int64_t> evaluations;
  std::vector<double> median;
  std::vector<double> q25;
  std::vector<double> q75;
  std::vector<int> runs;  ///< runs counted at each point
};

/// Median and quartiles of a sample.
struct Quartiles {
  double q25{0.0};
  double median{0.0};
  double q75{0.0};
  int n{0};
};

struct CampaignGroup {
  std::string name;
  std::vector<std::string> runs;  ///< run names with a file
  int runs_planned{0};
  int runs_finished{0};
  std::string objectives;  ///< "speed, stability"
  HypervolumeBand hypervolume;
  std::optional<Quartiles> final_hypervolume;
  /// Reconfigurable leg length used by the final populations, % of the range (0: shortest
  /// legs, 100: longest); empty without morphology genes.
  std::optional<Quartiles> length_used_percent;
};

/// The best group at one evaluation budget: the highest median hypervolume over its runs.
struct BudgetRanking {
  std::int64_t budget{0};
  std::vector<std::pair<std::string, Quartiles>> groups;  ///< those reaching it, best first
  /// The best against the runner-up (their runs' hypervolumes at the budget).
  std::optional<MannWhitneyResult> best_vs_next;
  double cliffs_delta{0.0};
};

struct GroupComparison {
  std::string a;
  std::string b;
  RunComparison values;  ///< objectives and parameters, Mann-Whitney U + Holm, Cliff's delta
  /// "morphology" and "control" discriminants (a test problem: "all" its genes).
  std::vector<std::pair<std::string, DiscriminantResult>> discriminants;
};

struct CampaignReport {
  std::string name;
  std::string dir;
  std::vector<CampaignGroup> groups;  ///< in grid order
  std::vector<BudgetRanking> budgets;
  std::vector<GroupComparison> comparisons;
  std::vector<GroupReevaluation> reevaluations;  ///< the campaign's re-evaluation, if it has one
  std::vector<std::string> notes;                ///< what could not be reported and why
};

/// Reads every run file of a campaign (finished or not) into the report.
/// @throws StoreError for an unreadable run file, naming it
CampaignReport buildCampaignReport(const CampaignFolder& folder);

/// Quartiles by linear interpolation between order statistics; needs a non-empty sample.
Quartiles quartilesOf(std::vector<double> values);

}  // namespace dyret
