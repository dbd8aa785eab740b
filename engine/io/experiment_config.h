#pragma once

#include <filesystem>
#include <string>

#include "engine/evo/experiment.h"

namespace dyret {

inline constexpr const char* kExperimentFormatVersion = "dyret-experiment/1";

/// Reads an experiment config (YAML, `format: dyret-experiment/1`); omitted keys take the
/// documented defaults. @throws ConfigError "<file>:<line>: <key>: <reason>"
ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source);
ExperimentConfig loadExperimentConfig(const std::filesystem::path& path);

}  // namespace dyret
