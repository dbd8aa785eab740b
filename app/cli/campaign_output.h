// How dyret-cli prints a campaign's status and report: text tables or JSON.
#pragma once

#include <string>
#include <vector>

#include "engine/campaign/campaign_report.h"
#include "engine/campaign/campaign_status.h"

namespace dyret::cli {

void printCampaignStatus(const std::string& dir, const std::vector<CampaignRunStatus>& runs);
std::string campaignStatusJson(const std::string& dir, const std::vector<CampaignRunStatus>& runs);

void printCampaignReport(const CampaignReport& report);
std::string campaignReportJson(const CampaignReport& report);

}  // namespace dyret::cli
