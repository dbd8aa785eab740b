#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dyret {

/// One field of a config struct, described once: its key in files, its label and unit for a
/// form, its range or its choices, and how to get and set it. A table of these drives the YAML
/// reader, the JSON writer and the workbench's form, so a name, a range or a default is written
/// in one place only (the default is the value of the config the reader starts from).
template <typename Config>
struct ConfigField {
  enum class Kind { kInteger, kNumber, kChoice, kFlag };
  std::string key;
  std::string label;
  std::string unit;  ///< "V", "s"; empty when none
  Kind kind{Kind::kNumber};
  double min{0.0};
  double max{0.0};
  int decimals{3};                   ///< digits a form shows (kNumber)
  std::vector<std::string> choices;  ///< kChoice
  std::function<double(const Config&)> number;  ///< kInteger, kNumber; kFlag as 0 or 1
  std::function<void(Config&, double)> setNumber;
  std::function<std::string(const Config&)> choice;  ///< kChoice
  std::function<void(Config&, const std::string&)> setChoice;
};

template <typename Config>
using ConfigFields = std::vector<ConfigField<Config>>;

/// A whole-number field held in `member` (int or std::uint64_t).
template <typename Config, typename Int>
ConfigField<Config> integerField(std::string key, std::string label, double min, double max,
                                 Int Config::*member) {
  ConfigField<Config> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = ConfigField<Config>::Kind::kInteger;
  f.min = min;
  f.max = max;
  f.number = [member](const Config& c) { return static_cast<double>(c.*member); };
  f.setNumber = [member](Config& c, double v) { c.*member = static_cast<Int>(v); };
  return f;
}

template <typename Config>
ConfigField<Config> numberField(std::string key, std::string label, std::string unit, double min,
                                double max, int decimals, double Config::*member) {
  ConfigField<Config> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.unit = std::move(unit);
  f.kind = ConfigField<Config>::Kind::kNumber;
  f.min = min;
  f.max = max;
  f.decimals = decimals;
  f.number = [member](const Config& c) { return c.*member; };
  f.setNumber = [member](Config& c, double v) { c.*member = v; };
  return f;
}

template <typename Config>
ConfigField<Config> flagField(std::string key, std::string label, bool Config::*member) {
  ConfigField<Config> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = ConfigField<Config>::Kind::kFlag;
  f.min = 0.0;
  f.max = 1.0;
  f.number = [member](const Config& c) { return c.*member ? 1.0 : 0.0; };
  f.setNumber = [member](Config& c, double v) { c.*member = v != 0.0; };
  return f;
}

/// A field whose value is one of `names` (an enum's, or plain words held as a string).
template <typename Config, typename Value>
ConfigField<Config> choiceField(std::string key, std::string label, Value Config::*member,
                                std::vector<std::pair<Value, std::string>> names) {
  ConfigField<Config> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = ConfigField<Config>::Kind::kChoice;
  for (const auto& [value, name] : names) {
    f.choices.push_back(name);
  }
  f.choice = [member, names](const Config& c) {
    for (const auto& [value, name] : names) {
      if (c.*member == value) return name;
    }
    return names.front().second;
  };
  f.setChoice = [member, names](Config& c, const std::string& text) {
    for (const auto& [value, name] : names) {
      if (name == text) c.*member = value;
    }
  };
  return f;
}

/// A field of a part of a config (`Outer::*part`), seen from the whole config.
template <typename Outer, typename Inner>
ConfigField<Outer> nestedField(const ConfigField<Inner>& inner, Inner Outer::*part) {
  ConfigField<Outer> f;
  f.key = inner.key;
  f.label = inner.label;
  f.unit = inner.unit;
  f.kind = static_cast<typename ConfigField<Outer>::Kind>(inner.kind);
  f.min = inner.min;
  f.max = inner.max;
  f.decimals = inner.decimals;
  f.choices = inner.choices;
  if (inner.number) {
    f.number = [get = inner.number, part](const Outer& c) { return get(c.*part); };
    f.setNumber = [set = inner.setNumber, part](Outer& c, double v) { set(c.*part, v); };
  }
  if (inner.choice) {
    f.choice = [get = inner.choice, part](const Outer& c) { return get(c.*part); };
    f.setChoice = [set = inner.setChoice, part](Outer& c, const std::string& v) {
      set(c.*part, v);
    };
  }
  return f;
}

/// The field with this key; nullptr when there is none.
template <typename Config>
const ConfigField<Config>* findField(const ConfigFields<Config>& fields, std::string_view key) {
  for (const ConfigField<Config>& f : fields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

/// True when `text` is one of the field's choices.
template <typename Config>
bool isChoice(const ConfigField<Config>& field, const std::string& text) {
  for (const std::string& c : field.choices) {
    if (c == text) return true;
  }
  return false;
}

}  // namespace dyret
