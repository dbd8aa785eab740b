#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "engine/gait/gait_params.h"
#include "engine/gait/ground_height.h"
#include "engine/model/morphology.h"

namespace dyret {

/// Where a gait came from (a run's individual, with its objectives).
struct Provenance {
  std::string run;
  std::optional<std::int64_t> individual;
  std::optional<std::int64_t> generation;
  std::map<std::string, double> objectives;
  std::string date;
  std::string tool;
  bool operator==(const Provenance&) const = default;
};

/// The content of a gait parameter file: phenotype values in real units, not genes.
struct GaitFile {
  /// The robot revision the gait was made for (a name such as dyret-2018); nullopt: not said.
  std::optional<std::string> robot;
  GaitParams gait{HighLevelGait{}};
  Morphology morphology;
  /// nullopt: the default rule (-430 - 0.8 (femur + tibia) mm).
  std::optional<GroundHeightRule> ground_height;
  std::optional<Provenance> provenance;
  bool operator==(const GaitFile&) const = default;

  GroundHeightRule groundRule() const { return ground_height.value_or(GroundHeightRule{}); }
};

enum class GaitFormat { kYaml, kJson, kDyretRos };

/// "yaml", "json", "dyret-ros"; nullopt for anything else.
std::optional<GaitFormat> parseGaitFormat(const std::string& name);

/// The schema version this program reads and writes.
inline constexpr const char* kGaitFormatVersion = "dyret-gait/1";

/// Reads a gait file: `format: dyret-gait/1` YAML or JSON, or a DyRET ROS gait configuration
/// (recognised by its `gaitType` key). Validation is strict: unknown keys, wrong types, NaN or
/// infinity, values outside the controller's ranges, a morphology outside `limits`, an unknown
/// format version, an empty or binary file.
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
GaitFile parseGaitFile(const std::string& text, const std::string& source,
                       const MorphologyLimits& limits = {});
GaitFile loadGaitFile(const std::filesystem::path& path, const MorphologyLimits& limits = {});

/// Text of a gait file in a format; YAML and JSON keep every value exactly.
std::string formatGaitFile(const GaitFile& file, GaitFormat format);
/// @throws ConfigError when the file cannot be written.
void saveGaitFile(const GaitFile& file, const std::filesystem::path& path, GaitFormat format);

}  // namespace dyret
