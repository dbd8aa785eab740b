#include "engine/core/format.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace dyret {

std::string formatNumber(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? "inf" : "-inf";
  }
  if (value == 0.0) {
    value = 0.0;  // no "-0"
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    return formatNumber(value);
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  const std::string text = buffer;
  // A value that rounds to zero prints without a sign ("-0.00" reads as a mistake).
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) {
    return text.substr(1);
  }
  return text;
}

std::vector<std::string> splitOnCommas(const std::string& text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

bool isFileName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name.front() == '.') {
    return false;
  }
  for (char c : name) {
    const bool allowed = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                         c == '+' || c == '_';
    if (!allowed) {
      return false;
    }
  }
  return true;
}

}  // namespace dyret
