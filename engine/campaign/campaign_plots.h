#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/campaign/campaign_report.h"

namespace dyret {

/// The report's plots as SVG documents, each with its file stem: "hypervolume" (median and
/// interquartile band per group over evaluations), "budgets" (each group's median hypervolume
/// at each budget) and "discriminant-<n>-<genes>" (both groups projected on the axis).
std::vector<std::pair<std::string, std::string>> campaignPlotsSvg(const CampaignReport& report);

}  // namespace dyret
