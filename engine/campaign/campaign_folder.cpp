#include "engine/campaign/campaign_folder.h"

#include <system_error>

#include "engine/core/error.h"
#include "engine/core/text_file.h"

namespace dyret {

namespace {

constexpr const char* kCampaignCopy = "campaign.yaml";
constexpr const char* kBaseCopy = "base-experiment.yaml";
constexpr const char* kRunsFolder = "runs";

std::string readOrFail(const std::filesystem::path& path, const std::string& what) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": " + what + ": no such file or not readable");
  }
  return *text;
}

CampaignPlan planOf(const std::string& campaign_text, const std::string& base_text,
                    const std::string& source) {
  return expandCampaign(parseCampaignSpec(campaign_text, source), base_text, source);
}

}  // namespace

std::filesystem::path CampaignFolder::runPath(const PlannedRun& run) const {
  return dir / kRunsFolder / (run.name + ".db");
}

CampaignFolder prepareCampaignFolder(const std::filesystem::path& campaign_file,
                                     const std::filesystem::path& dir) {
  const std::string text = readOrFail(campaign_file, "the campaign file");
  const CampaignSpec spec = parseCampaignSpec(text, campaign_file.string());
  const std::filesystem::path base = campaign_file.parent_path() / spec.base;
  const auto base_text = readWholeFile(base);
  if (!base_text) {
    throw ConfigError(campaign_file.string() + ": base: " + base.string() +
                      ": no such file or not readable");
  }
  CampaignFolder folder{dir, expandCampaign(spec, *base_text, campaign_file.string())};

  std::error_code error;
  if (std::filesystem::exists(dir / kCampaignCopy, error)) {
    // Made before: it must be the same campaign over the same base.
    const std::string kept = readOrFail(dir / kCampaignCopy, "the campaign's copy");
    const std::string kept_base = readOrFail(dir / kBaseCopy, "the base experiment's copy");
    if (kept != text) {
      throw ConfigError(dir.string() + ": holds a campaign made from another file than " +
                        campaign_file.string() + " (see " + (dir / kCampaignCopy).string() +
                        "); use another --out");
    }
    if (kept_base != *base_text) {
      throw ConfigError(dir.string() + ": its campaign was made from another version of " +
                        base.string() + " (see " + (dir / kBaseCopy).string() +
                        "); use another --out");
    }
    std::filesystem::create_directories(dir / kRunsFolder, error);
    return folder;
  }
  if (std::filesystem::exists(dir, error)) {
    if (!std::filesystem::is_directory(dir, error)) {
      throw ConfigError(dir.string() + ": is a file, not a campaign folder");
    }
    if (!std::filesystem::is_empty(dir, error)) {
      throw ConfigError(dir.string() + ": is not empty and holds no campaign; use another --out");
    }
  }
  std::filesystem::create_directories(dir / kRunsFolder, error);
  if (error) {
    throw ConfigError(dir.string() + ": cannot be made (" + error.message() + ")");
  }
  // The campaign's copy last: a folder with it is whole.
  writeFileAtomically(dir / kBaseCopy, *base_text);
  writeFileAtomically(dir / kCampaignCopy, text);
  return folder;
}

CampaignFolder openCampaignFolder(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw ConfigError(dir.string() + ": no such campaign folder");
  }
  if (!std::filesystem::exists(dir / kCampaignCopy, error)) {
    throw ConfigError(dir.string() + ": not a campaign folder (no " + kCampaignCopy + ")");
  }
  const std::string text = readOrFail(dir / kCampaignCopy, "the campaign's copy");
  const std::string base_text = readOrFail(dir / kBaseCopy, "the base experiment's copy");
  return CampaignFolder{dir, planOf(text, base_text, (dir / kCampaignCopy).string())};
}

}  // namespace dyret
