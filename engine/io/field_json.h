#pragma once

#include <nlohmann/json.hpp>

#include "engine/core/config_field.h"

namespace dyret::io_detail {

/// A config as a JSON object of its described fields: numbers, true/false, choice names.
template <typename Config>
nlohmann::json fieldsJson(const ConfigFields<Config>& fields, const Config& config) {
  using Kind = typename ConfigField<Config>::Kind;
  nlohmann::json json = nlohmann::json::object();
  for (const ConfigField<Config>& f : fields) {
    switch (f.kind) {
      case Kind::kChoice:
        json[f.key] = f.choice(config);
        break;
      case Kind::kFlag:
        json[f.key] = f.number(config) != 0.0;
        break;
      case Kind::kInteger:
        json[f.key] = static_cast<std::int64_t>(f.number(config));
        break;
      case Kind::kNumber:
        json[f.key] = f.number(config);
        break;
    }
  }
  return json;
}

}  // namespace dyret::io_detail
