#pragma once

#include <filesystem>

#include "engine/io/campaign_file.h"

namespace dyret {

/// A campaign's folder: `campaign.yaml` and `base-experiment.yaml` (copies of what it was made
/// from, so that it stays the same campaign when those files change) and `runs/NAME.db`.
struct CampaignFolder {
  std::filesystem::path dir;
  CampaignPlan plan;

  std::filesystem::path runPath(const PlannedRun& run) const;
};

/// Makes a folder for the campaign of `campaign_file`, or reopens the folder made from it before.
/// @throws ConfigError when the file is bad, or the folder holds something else (another
///         campaign, other files)
CampaignFolder prepareCampaignFolder(const std::filesystem::path& campaign_file,
                                     const std::filesystem::path& dir);

/// Opens a campaign folder made by prepareCampaignFolder.
/// @throws ConfigError naming the folder or its file
CampaignFolder openCampaignFolder(const std::filesystem::path& dir);

}  // namespace dyret
