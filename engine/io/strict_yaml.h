// engine/io: gait parameter files and (later) experiment configs in YAML with a versioned schema,
// exports for the robot's own software, and strict validation that names file, line and field.
// The only yaml-cpp and JSON user. Depends on core/, model/, gait/.
//
// This header is internal to io/: strict reading helpers over yaml-cpp nodes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace dyret::io_detail {

/// Parses a whole YAML (or JSON) document. Rejects empty files, binary data, invalid UTF-8 and
/// syntax errors, and a top level that is not a mapping.
/// @throws ConfigError "<source>:<line>: <reason>"
YAML::Node loadDocument(const std::string& text, const std::string& source);

/// "<source>:<line>" of a node (1-based line), or just the source when the node has no mark.
std::string location(const std::string& source, const YAML::Node& node);

/// A mapping read strictly: duplicate keys, unknown keys, wrong types and non-finite numbers are
/// errors that name the file, line and key path (e.g. "gait.step_length_mm").
class MapReader {
 public:
  /// @param path key path of this map ("" for the document).
  MapReader(const YAML::Node& node, std::string path, const std::string& source);

  bool has(const std::string& key) const;
  /// The child node; marks the key as known. @throws ConfigError when missing.
  YAML::Node require(const std::string& key);
  /// The child node or an undefined node when absent; marks the key as known.
  YAML::Node optional(const std::string& key);

  double number(const std::string& key);
  std::optional<double> optionalNumber(const std::string& key);
  std::int64_t integer(const std::string& key);
  std::string string(const std::string& key);
  std::optional<std::string> optionalString(const std::string& key);
  std::optional<bool> optionalBool(const std::string& key);

  /// Full key path of a child, for messages.
  std::string childPath(const std::string& key) const;
  /// @throws ConfigError at the line of `key` (or of this map when absent).
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  /// Fails on the first key not in `allowed` (so a misspelt key is reported before the key it
  /// was meant to be is reported missing); the allowed keys count as known.
  void allowOnly(const std::vector<std::string>& allowed);
  /// Call after reading: any key not asked for is an error.
  void finish() const;

  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> known_;
};

/// A finite number from a plain scalar node.
double readNumber(const YAML::Node& node, const std::string& path, const std::string& source);
std::int64_t readInteger(const YAML::Node& node, const std::string& path,
                         const std::string& source);
std::string readString(const YAML::Node& node, const std::string& path, const std::string& source);
/// A sequence of finite numbers.
std::vector<double> readNumberList(const YAML::Node& node, const std::string& path,
                                   const std::string& source);

[[noreturn]] void failAt(const std::string& source, const YAML::Node& node, const std::string& path,
                         const std::string& reason);

}  // namespace dyret::io_detail
