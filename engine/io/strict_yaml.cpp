#include "engine/io/strict_yaml.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/text_file.h"

namespace dyret::io_detail {

namespace {

bool isValidUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    if (c < 0x80) {
      extra = 0;
    } else if ((c & 0xE0) == 0xC0 && c >= 0xC2) {
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
    } else if ((c & 0xF8) == 0xF0 && c <= 0xF4) {
      extra = 3;
    } else {
      return false;
    }
    if (i + extra >= text.size()) {
      return false;
    }
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) {
        return false;
      }
    }
    i += extra + 1;
  }
  return true;
}

/// True when nothing but white space and comments is in the text.
bool isBlank(const std::string& text) {
  bool in_comment = false;
  for (char c : text) {
    if (in_comment) {
      in_comment = c != '\n';
    } else if (c == '#') {
      in_comment = true;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
      return false;
    }
  }
  return true;
}

std::string joinPath(const std::string& path, const std::string& key) {
  const std::string shown = excerpt(key, 40);
  return path.empty() ? shown : path + "." + shown;
}

const char* nodeKind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "empty";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "a quoted string" : "a string";
    default:
      return "nothing";
  }
}

}  // namespace

std::string location(const std::string& source, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) {
    return source;
  }
  return source + ":" + std::to_string(mark.line + 1);
}

void failAt(const std::string& source, const YAML::Node& node, const std::string& path,
            const std::string& reason) {
  throw ConfigError(location(source, node) + ": " + (path.empty() ? "" : path + ": ") + reason);
}

YAML::Node loadDocument(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos || !isValidUtf8(text)) {
    throw ConfigError(source + ": not a text file (binary data or invalid UTF-8)");
  }
  if (isBlank(text)) {
    throw ConfigError(source + ": the file is empty");
  }
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string where =
        e.mark.is_null() ? source : source + ":" + std::to_string(e.mark.line + 1);
    throw ConfigError(where + ": YAML syntax error: " + e.msg);
  }
  if (!document.IsMap()) {
    throw ConfigError(location(source, document) + ": expected a mapping of keys at the top, got " +
                      nodeKind(document));
  }
  return document;
}

MapReader::MapReader(const YAML::Node& node, std::string path, const std::string& source)
    : node_(node), path_(std::move(path)), source_(source) {
  if (!node_.IsMap()) {
    failAt(source_, node_, path_, std::string("expected a mapping, got ") + nodeKind(node_));
  }
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      failAt(source_, entry.first, path_, "keys must be plain names");
    }
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      failAt(source_, entry.first, joinPath(path_, key), "duplicate key");
    }
  }
}

bool MapReader::has(const std::string& key) const {
  return node_[key].IsDefined();
}

std::string MapReader::childPath(const std::string& key) const {
  return joinPath(path_, key);
}

void MapReader::fail(const std::string& key, const std::string& reason) const {
  const YAML::Node child = node_[key];
  failAt(source_, child.IsDefined() ? child : node_, childPath(key), reason);
}

YAML::Node MapReader::require(const std::string& key) {
  known_.insert(key);
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) {
    failAt(source_, node_, childPath(key), "missing");
  }
  return child;
}

YAML::Node MapReader::optional(const std::string& key) {
  known_.insert(key);
  return node_[key];
}

double MapReader::number(const std::string& key) {
  return readNumber(require(key), childPath(key), source_);
}

std::optional<double> MapReader::optionalNumber(const std::string& key) {
  const YAML::Node child = optional(key);
  if (!child.IsDefined()) {
    return std::nullopt;
  }
  return readNumber(child, childPath(key), source_);
}

std::int64_t MapReader::integer(const std::string& key) {
  return readInteger(require(key), childPath(key), source_);
}

std::string MapReader::string(const std::string& key) {
  return readString(require(key), childPath(key), source_);
}

std::optional<std::string> MapReader::optionalString(const std::string& key) {
  const YAML::Node child = optional(key);
  if (!child.IsDefined()) {
    return std::nullopt;
  }
  return readString(child, childPath(key), source_);
}

std::optional<bool> MapReader::optionalBool(const std::string& key) {
  const YAML::Node child = optional(key);
  if (!child.IsDefined()) {
    return std::nullopt;
  }
  const std::string text = child.IsScalar() ? child.Scalar() : "";
  if (child.IsScalar() && child.Tag() != "!" && (text == "true" || text == "false")) {
    return text == "true";
  }
  failAt(source_, child, childPath(key), "expected true or false");
}

void MapReader::allowOnly(const std::vector<std::string>& allowed) {
  known_.insert(allowed.begin(), allowed.end());
  finish();
}

void MapReader::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (known_.count(key) == 0) {
      std::string allowed;
      for (const auto& k : known_) {
        allowed += (allowed.empty() ? "" : ", ") + k;
      }
      failAt(source_, entry.first, childPath(key),
             "unknown key (expected one of: " + allowed + ")");
    }
  }
}

double readNumber(const YAML::Node& node, const std::string& path, const std::string& source) {
  if (!node.IsScalar() || node.Tag() == "!") {
    failAt(source, node, path, std::string("expected a number, got ") + nodeKind(node));
  }
  const std::string& text = node.Scalar();
  const std::string lowered = [&] {
    std::string t;
    for (char c : text) {
      t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return t;
  }();
  if (lowered.find("nan") != std::string::npos || lowered.find("inf") != std::string::npos) {
    failAt(source, node, path, "must be a finite number, got '" + excerpt(text) + "'");
  }
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || begin == end) {
    failAt(source, node, path, "expected a number, got '" + excerpt(text) + "'");
  }
  if (!std::isfinite(value)) {
    failAt(source, node, path, "must be a finite number, got '" + excerpt(text) + "'");
  }
  return value;
}

std::int64_t readInteger(const YAML::Node& node, const std::string& path,
                         const std::string& source) {
  if (!node.IsScalar() || node.Tag() == "!") {
    failAt(source, node, path, std::string("expected a whole number, got ") + nodeKind(node));
  }
  const std::string& text = node.Scalar();
  std::int64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || text.empty()) {
    failAt(source, node, path, "expected a whole number, got '" + excerpt(text) + "'");
  }
  return value;
}

std::string readString(const YAML::Node& node, const std::string& path, const std::string& source) {
  if (!node.IsScalar()) {
    failAt(source, node, path, std::string("expected text, got ") + nodeKind(node));
  }
  return node.Scalar();
}

std::vector<double> readNumberList(const YAML::Node& node, const std::string& path,
                                   const std::string& source) {
  if (!node.IsSequence()) {
    failAt(source, node, path, std::string("expected a list of numbers, got ") + nodeKind(node));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(readNumber(node[i], path + "[" + std::to_string(i) + "]", source));
  }
  return values;
}

}  // namespace dyret::io_detail
