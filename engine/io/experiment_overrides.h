#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dyret {

/// One top-level key of an experiment config to change: a YAML value ("8", "ice",
/// "[speed, stability]"), or nullopt to remove the key.
struct ConfigOverride {
  std::string key;
  std::optional<std::string> yaml_value;
};

/// Applies `overrides` to the top level of an experiment config and returns the new text, checked
/// by the config reader (so a bad value is reported by field). Used by the workbench's new-run
/// form; comments of the original are not kept.
/// @throws ConfigError "<source>: <key>: <reason>"
/// Applies `overrides` to the top level of a config's YAML text without checking the result
/// (the caller does); comments are not kept.
/// @throws ConfigError "<source>: <key>: not a YAML value (...)"
std::string applyExperimentOverrides(const std::string& text, const std::string& source,
                                     const std::vector<ConfigOverride>& overrides);

std::string overrideExperimentKeys(const std::string& text, const std::string& source,
                                   const std::vector<ConfigOverride>& overrides);

}  // namespace dyret
