#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/campaign/campaign_folder.h"

namespace dyret {

/// Where one run of a campaign is.
struct CampaignRunStatus {
  enum class State { kNotStarted, kUnfinished, kFinished, kUnreadable };
  std::string name;
  std::string group;
  State state{State::kNotStarted};
  std::int64_t evaluations{0};
  std::int64_t evaluations_planned{0};
  double hypervolume{0.0};  ///< of every evaluation so far
  std::string problem;      ///< why an unreadable run file is
};

const char* stateName(CampaignRunStatus::State state);

/// Every planned run's state, in grid order (read-only: also while the campaign runs).
std::vector<CampaignRunStatus> campaignStatus(const CampaignFolder& folder);

}  // namespace dyret
