#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/campaign/campaign_folder.h"
#include "engine/stats/nonparametric.h"

namespace dyret {

/// An individual a campaign walks again: the run it is from and its evolved objectives.
struct ChosenIndividual {
  std::size_t run{0};  ///< index into the plan's runs
  std::int64_t id{0};
  std::vector<double> objectives;
};

/// The individuals of a group to re-evaluate: the non-dominated members of its runs' final
/// populations, spread evenly along the first objective (best first); all when there are fewer.
/// @throws StoreError for an unreadable run file
std::vector<ChosenIndividual> chosenIndividuals(const CampaignFolder& folder,
                                                const std::string& group, int count);

/// The groups whose individuals are re-evaluated (the campaign's list, or every group).
std::vector<std::string> reevaluatedGroups(const CampaignFolder& folder);

/// Makes the walks of the campaign's re-evaluation not made yet (a killed one goes on where it
/// stopped: walk i always has the noise seed of index i), `jobs` runs at once. Needs every run
/// of the re-evaluated groups finished.
/// @param on_walk called after each walk (run name, individual, condition), one at a time
/// @return false when stopped before the end
bool runReevaluations(const CampaignFolder& folder, int jobs, const std::atomic<bool>* stop,
                      const std::function<void(const std::string& run, std::int64_t individual,
                                               const std::string& condition)>& on_walk);

/// One individual's re-evaluation: its samples per condition and objective.
struct ReevaluatedIndividual {
  std::string run;
  std::int64_t id{0};
  std::vector<double> evolved;                            ///< its objectives in the run
  std::vector<std::vector<std::vector<double>>> samples;  ///< [condition][objective][walk]
};

/// Two conditions compared for one individual and objective.
struct ConditionComparison {
  std::string run;
  std::int64_t individual{0};
  std::string objective;
  std::string a;  ///< condition names
  std::string b;
  MannWhitneyResult test;
  double p_holm{1.0};  ///< Holm over every comparison of the group
  double cliffs_delta{0.0};
};

struct GroupReevaluation {
  std::string group;
  std::vector<std::string> objectives;
  std::vector<std::string> conditions;
  std::vector<ReevaluatedIndividual> individuals;
  std::vector<ConditionComparison> comparisons;
  int walks_missing{0};  ///< planned walks not made yet
};

/// What the re-evaluation found so far (empty when the campaign has none or its runs are not
/// finished).
std::vector<GroupReevaluation> readReevaluations(const CampaignFolder& folder);

}  // namespace dyret
