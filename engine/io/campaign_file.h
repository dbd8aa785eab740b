// A campaign: one base experiment and a grid of values for its keys (complexity x seed,
// voltage x seed, ...), expanded into one run per grid point.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/experiment_overrides.h"

namespace dyret {

inline constexpr const char* kCampaignFormatVersion = "dyret-campaign/1";

/// One axis of the grid: a top-level experiment key and the YAML values it takes, or a named
/// axis whose values each set several keys (`- {name: speed, objectives: [speed],
/// population: 8}`).
struct CampaignAxis {
  std::string key;
  std::vector<std::string> values;  ///< YAML values as written ("0.5", "lab-carpet"), or names
  /// What each value sets (the key to the value, or a named value's keys).
  std::vector<std::vector<ConfigOverride>> settings;
};

/// Where the chosen individuals walk again: any of voltage, surface and protocol (else the run's).
struct ReevaluationCondition {
  std::string name;  ///< "12V"
  std::optional<double> voltage_v;
  std::string surface;   ///< a preset name or surface file; empty: the run's
  std::string protocol;  ///< empty: the run's
};

/// After the runs: individuals of the final populations walk again, N times in each condition
/// (P3: five individuals of the 14.8 V runs, 10 times at both voltages).
struct CampaignReevaluation {
  std::vector<std::string> groups;  ///< whose runs' individuals (empty: every group)
  int individuals{5};               ///< per group, spread along the front of its final populations
  int times{10};
  std::vector<ReevaluationCondition> conditions;
};

/// A campaign file (`format: dyret-campaign/1`) as written.
struct CampaignSpec {
  std::string name;
  std::string base;                 ///< the base experiment, relative to the campaign file
  std::vector<ConfigOverride> set;  ///< keys set on every run
  std::vector<CampaignAxis> grid;   ///< in the file's order; the first varies slowest
  std::string replicate{"seed"};    ///< the axis whose runs are repeats of one group
  std::vector<long long> budgets;   ///< evaluation budgets the report ranks the groups at
  std::vector<std::pair<std::string, std::string>> compare;  ///< pairs of group names
  std::optional<CampaignReevaluation> reevaluation;
};

/// Reads a campaign file.
/// @throws ConfigError "<source>:<line>: <key>: <reason>"
CampaignSpec parseCampaignSpec(const std::string& text, const std::string& source);

/// One run of a campaign.
struct PlannedRun {
  std::string name;   ///< its file's stem: "complexity-0.5_seed-3"
  std::string group;  ///< the grid point without the replicate axis: "complexity=0.5" (or "all")
  std::vector<std::pair<std::string, std::string>> point;  ///< axis key -> value
  std::string config_text;              ///< the base experiment with `set` and the point applied
  std::int64_t evaluations_planned{0};  ///< generations x population of that config
};

struct CampaignPlan {
  CampaignSpec spec;
  std::vector<PlannedRun> runs;     ///< in grid order
  std::vector<std::string> groups;  ///< in grid order, each once
};

/// Expands a campaign over its base experiment's text: every run's config is checked by the
/// experiment reader, so a bad grid value names the run and the key. Groups named under
/// `compare:` must exist.
/// @throws ConfigError "<source>: ..." naming the run and the key
CampaignPlan expandCampaign(const CampaignSpec& spec, const std::string& base_text,
                            const std::string& source);

/// Reads a campaign file and its base experiment (relative to the file).
/// @throws ConfigError naming the file and the key
CampaignPlan loadCampaign(const std::filesystem::path& path);

}  // namespace dyret
