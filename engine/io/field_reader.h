#pragma once

#include <string>
#include <vector>

#include "engine/core/config_field.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"

namespace dyret::io_detail {

/// The keys of a field table (for MapReader::allowOnly), with `others` after them.
template <typename Config>
std::vector<std::string> fieldKeys(const ConfigFields<Config>& fields,
                                   std::vector<std::string> others = {}) {
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.push_back(f.key);
  keys.insert(keys.end(), others.begin(), others.end());
  return keys;
}

/// Reads one described field from `map` into `config`; an absent key keeps the value `config`
/// has (its default). A value out of range or not among the choices fails at its line.
template <typename Config>
void readField(MapReader& map, const ConfigField<Config>& field, Config& config) {
  using Kind = typename ConfigField<Config>::Kind;
  const std::string& key = field.key;
  if (!map.has(key)) {
    map.optional(key);
    return;
  }
  switch (field.kind) {
    case Kind::kInteger: {
      const std::int64_t value = map.integer(key);
      if (double(value) < field.min || double(value) > field.max) {
        map.fail(key, std::to_string(value) + " is outside [" +
                          std::to_string(std::int64_t(field.min)) + ", " +
                          std::to_string(std::int64_t(field.max)) + "]");
      }
      field.setNumber(config, double(value));
      return;
    }
    case Kind::kNumber: {
      const double value = map.number(key);
      if (value < field.min || value > field.max) {
        map.fail(key, formatNumber(value) + " is outside [" + formatNumber(field.min) + ", " +
                          formatNumber(field.max) + "]");
      }
      field.setNumber(config, value);
      return;
    }
    case Kind::kFlag:
      field.setNumber(config, *map.optionalBool(key) ? 1.0 : 0.0);
      return;
    case Kind::kChoice: {
      const std::string value = map.string(key);
      if (!isChoice(field, value)) {
        std::string list;
        for (const auto& c : field.choices) list += (list.empty() ? "" : ", ") + c;
        map.fail(key, "'" + excerpt(value) + "' is not one of " + list);
      }
      field.setChoice(config, value);
      return;
    }
  }
}

/// Reads every field of the table, in its order.
template <typename Config>
void readFields(MapReader& map, const ConfigFields<Config>& fields, Config& config) {
  for (const auto& f : fields) readField(map, f, config);
}

}  // namespace dyret::io_detail
