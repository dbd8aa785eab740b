#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/evo/experiment.h"

namespace dyret {

inline constexpr const char* kExperimentFormatVersion = "dyret-experiment/1";

/// Reads an experiment config (YAML, `format: dyret-experiment/1`); omitted keys take the
/// documented defaults. The robot is the revision the `robot:` key names (a bundled name or a
/// revision file), else `unnamed_robot`, else dyret-2019.
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source,
                                       const std::optional<RobotRevision>& unnamed_robot = {});
ExperimentConfig loadExperimentConfig(const std::filesystem::path& path);

}  // namespace dyret
