#include "engine/io/experiment_overrides.h"

#include <yaml-cpp/yaml.h>

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"

namespace dyret {

std::string applyExperimentOverrides(const std::string& text, const std::string& source,
                                     const std::vector<ConfigOverride>& overrides) {
  YAML::Node root = YAML::Load(text);
  for (const auto& change : overrides) {
    if (!change.yaml_value) {
      root.remove(change.key);
      continue;
    }
    try {
      root[change.key] = YAML::Load(*change.yaml_value);
    } catch (const YAML::Exception& e) {
      throw ConfigError(source + ": " + change.key + ": not a YAML value (" + e.msg + ")");
    }
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string overrideExperimentKeys(const std::string& text, const std::string& source,
                                   const std::vector<ConfigOverride>& overrides) {
  // The original must be a valid config first, so errors point at the file, not the form.
  parseExperimentConfig(text, source);
  std::string result = applyExperimentOverrides(text, source, overrides);
  parseExperimentConfig(result, source + " (as changed in the form)");
  return result;
}

}  // namespace dyret
