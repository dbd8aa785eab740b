#include "engine/campaign/campaign_status.h"

#include "engine/store/run_report_builder.h"

namespace dyret {

const char* stateName(CampaignRunStatus::State state) {
  switch (state) {
    case CampaignRunStatus::State::kNotStarted:
      return "not started";
    case CampaignRunStatus::State::kUnfinished:
      return "unfinished";
    case CampaignRunStatus::State::kFinished:
      return "finished";
    case CampaignRunStatus::State::kUnreadable:
      return "unreadable";
  }
  return "?";
}

std::vector<CampaignRunStatus> campaignStatus(const CampaignFolder& folder) {
  std::vector<CampaignRunStatus> out;
  for (const auto& run : folder.plan.runs) {
    CampaignRunStatus status;
    status.name = run.name;
    status.group = run.group;
    status.evaluations_planned = run.evaluations_planned;
    const auto path = folder.runPath(run);
    std::error_code error;
    if (std::filesystem::exists(path, error)) {
      try {
        const auto store = RunStore::open(path, RunAccess::kRead);
        const RunReport report = buildRunReport(*store);
        status.state = report.finished ? CampaignRunStatus::State::kFinished
                                       : CampaignRunStatus::State::kUnfinished;
        status.evaluations = static_cast<std::int64_t>(report.evaluations.size());
        status.hypervolume = report.final_hypervolume;
      } catch (const std::exception& e) {
        status.state = CampaignRunStatus::State::kUnreadable;
        status.problem = e.what();
      }
    }
    out.push_back(std::move(status));
  }
  return out;
}

}  // namespace dyret
