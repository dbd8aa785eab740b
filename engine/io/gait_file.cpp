#include "engine/io/gait_file.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/dyret_ros_format.h"
#include "engine/io/dyret_ros_reader.h"
#include "engine/io/strict_yaml.h"

namespace dyret {

using io_detail::MapReader;

namespace {

void checkRange(const MapReader& map, const std::string& key, double value,
                const GaitField& field) {
  if (value < field.min || value > field.max) {
    const std::string unit = field.unit.empty() ? "" : " " + std::string(field.unit);
    map.fail(key, formatNumber(value) + " is outside [" + formatNumber(field.min) + ", " +
                      formatNumber(field.max) + "]" + unit);
  }
}

/// Reads every field of the controller from the `gait` map, checking the ranges.
GaitParams readGait(MapReader& map, const std::string& controller) {
  GaitParams gait = controller == "high_level" ? GaitParams{HighLevelGait{}}
                                               : GaitParams{VariableComplexityGait{}};
  const auto& fields = gaitFields(controller);
  std::vector<std::string> keys;
  for (const GaitField& field : fields) {
    keys.emplace_back(field.key);
  }
  map.allowOnly(keys);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const GaitField& field = fields[i];
    const std::string key(field.key);
    if (field.component < 0) {
      const bool optional = key == "spline_scaling";
      const std::optional<double> value =
          optional ? map.optionalNumber(key) : std::optional<double>(map.number(key));
      if (value) {
        checkRange(map, key, *value, field);
        setGaitFieldValue(gait, i, *value);
      }
      continue;
    }
    // A point: [x, y, z], read once at its first component.
    if (field.component != 0) {
      continue;
    }
    const YAML::Node node = map.require(key);
    const auto values = io_detail::readNumberList(node, map.childPath(key), map.source());
    if (values.size() != 3) {
      map.fail(key, "expected [x, y, z], got " + std::to_string(values.size()) + " numbers");
    }
    for (int c = 0; c < 3; ++c) {
      const GaitField& component = fields[i + c];
      if (values[c] < component.min || values[c] > component.max) {
        const char* axis = c == 0 ? "x" : (c == 1 ? "y" : "z");
        map.fail(key, std::string(axis) + " = " + formatNumber(values[c]) + " is outside [" +
                          formatNumber(component.min) + ", " + formatNumber(component.max) +
                          "] mm");
      }
      setGaitFieldValue(gait, i + c, values[c]);
    }
  }
  map.finish();
  return gait;
}

/// A number for all legs or a list [fl, fr, br, bl].
std::array<double, 4> readPerLeg(MapReader& map, const std::string& key) {
  const YAML::Node node = map.require(key);
  std::array<double, 4> values{};
  if (node.IsSequence()) {
    const auto list = io_detail::readNumberList(node, map.childPath(key), map.source());
    if (list.size() != 4) {
      map.fail(key,
               "expected one number or four [fl, fr, br, bl], got " + std::to_string(list.size()));
    }
    std::copy(list.begin(), list.end(), values.begin());
  } else {
    values.fill(io_detail::readNumber(node, map.childPath(key), map.source()));
  }
  return values;
}

Morphology readMorphology(MapReader& map, const MorphologyLimits& limits) {
  map.allowOnly({"femur_extension_mm", "tibia_extension_mm"});
  const auto femur = readPerLeg(map, "femur_extension_mm");
  const auto tibia = readPerLeg(map, "tibia_extension_mm");
  map.finish();
  const auto check = [&map](const std::array<double, 4>& values, const ExtensionRange& range,
                            const char* key) {
    for (Leg leg : kAllLegs) {
      const double value = values[legIndex(leg)];
      if (value < range.min_mm || value > range.max_mm) {
        map.fail(key, "leg " + std::string(legCode(leg)) + ": " + formatNumber(value) +
                          " is outside the joint limits [" + formatNumber(range.min_mm) + ", " +
                          formatNumber(range.max_mm) + "] mm");
      }
    }
  };
  check(femur, limits.femur, "femur_extension_mm");
  check(tibia, limits.tibia, "tibia_extension_mm");
  std::array<LegExtension, 4> legs;
  for (int i = 0; i < 4; ++i) {
    legs[i] = LegExtension{femur[i], tibia[i]};
  }
  return Morphology::perLeg(legs, limits);
}

std::optional<GroundHeightRule> readGroundHeight(MapReader& document) {
  const YAML::Node node = document.optional("ground_height_mm");
  if (!node.IsDefined()) {
    return std::nullopt;
  }
  if (node.IsScalar() && node.Scalar() == "dyret2019") {
    return GroundHeightRule::dyret2019();
  }
  if (node.IsScalar() && node.Scalar() == "thesis") {
    return GroundHeightRule::thesis();
  }
  if (!node.IsScalar() || node.Tag() == "!") {
    document.fail("ground_height_mm", "expected a number (mm), 'thesis' or 'dyret2019'");
  }
  double height = 0.0;
  try {
    height = io_detail::readNumber(node, "ground_height_mm", document.source());
  } catch (const ConfigError&) {
    document.fail("ground_height_mm",
                  "expected a number (mm), 'thesis' or 'dyret2019', got '" + excerpt(node.Scalar()) + "'");
  }
  if (height > -100.0 || height < -800.0) {
    document.fail("ground_height_mm", formatNumber(height) + " is outside [-800, -100] mm");
  }
  return GroundHeightRule::fixed(height);
}

Provenance readProvenance(MapReader& map) {
  map.allowOnly({"run", "individual", "generation", "objectives", "date", "tool"});
  Provenance p;
  p.run = map.optionalString("run").value_or("");
  if (map.has("individual")) {
    p.individual = map.integer("individual");
  } else {
    map.optional("individual");
  }
  if (map.has("generation")) {
    p.generation = map.integer("generation");
  } else {
    map.optional("generation");
  }
  if (const YAML::Node objectives = map.optional("objectives"); objectives.IsDefined()) {
    MapReader reader(objectives, map.childPath("objectives"), map.source());
    for (const auto& entry : objectives) {
      const std::string name = entry.first.Scalar();
      p.objectives[name] = reader.number(name);
    }
    reader.finish();
  }
  p.date = map.optionalString("date").value_or("");
  p.tool = map.optionalString("tool").value_or("");
  map.finish();
  return p;
}

GaitFile readNativeGaitFile(const YAML::Node& document, const std::string& source,
                            const MorphologyLimits& limits) {
  MapReader root(document, "", source);
  root.allowOnly(
      {"format", "robot", "controller", "gait", "morphology", "ground_height_mm", "provenance"});
  const std::string format = root.string("format");
  if (format != kGaitFormatVersion) {
    root.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                            kGaitFormatVersion + ")");
  }
  const std::string controller = root.string("controller");
  if (controller != "high_level" && controller != "variable_complexity") {
    root.fail("controller", "unknown controller '" + controller +
                                "' (expected high_level or variable_complexity)");
  }
  GaitFile file;
  file.robot = root.optionalString("robot");
  if (file.robot && (file.robot->empty() || file.robot->size() > 64)) {
    root.fail("robot", "expected the name of a robot revision (dyret-2018, dyret-2019)");
  }
  {
    MapReader gait(root.require("gait"), "gait", source);
    file.gait = readGait(gait, controller);
  }
  if (const YAML::Node node = root.optional("morphology"); node.IsDefined()) {
    MapReader morphology(node, "morphology", source);
    file.morphology = readMorphology(morphology, limits);
  }
  file.ground_height = readGroundHeight(root);
  if (const YAML::Node node = root.optional("provenance"); node.IsDefined()) {
    MapReader provenance(node, "provenance", source);
    file.provenance = readProvenance(provenance);
  }
  root.finish();
  return file;
}

// ---- writing ----

void emitNumber(YAML::Emitter& out, double value) {
  out << formatNumber(value);
}

void emitPerLeg(YAML::Emitter& out, const Morphology& m, double LegExtension::*member) {
  if (m.isUniform()) {
    emitNumber(out, m.leg(Leg::kFrontLeft).*member);
    return;
  }
  out << YAML::Flow << YAML::BeginSeq;
  for (Leg leg : kAllLegs) {
    emitNumber(out, m.leg(leg).*member);
  }
  out << YAML::EndSeq;
}

std::string formatYaml(const GaitFile& file) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kGaitFormatVersion;
  if (file.robot) {
    out << YAML::Key << "robot" << YAML::Value << YAML::DoubleQuoted << *file.robot;
  }
  out << YAML::Key << "controller" << YAML::Value << std::string(controllerName(file.gait));
  out << YAML::Key << "gait" << YAML::Value << YAML::BeginMap;
  const auto& fields = gaitFields(file.gait);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].component > 0) {
      continue;
    }
    out << YAML::Key << std::string(fields[i].key) << YAML::Value;
    if (fields[i].component < 0) {
      emitNumber(out, gaitFieldValue(file.gait, i));
    } else {
      out << YAML::Flow << YAML::BeginSeq;
      for (int c = 0; c < 3; ++c) {
        emitNumber(out, gaitFieldValue(file.gait, i + c));
      }
      out << YAML::EndSeq;
    }
  }
  out << YAML::EndMap;
  out << YAML::Key << "morphology" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "femur_extension_mm" << YAML::Value;
  emitPerLeg(out, file.morphology, &LegExtension::femur_mm);
  out << YAML::Key << "tibia_extension_mm" << YAML::Value;
  emitPerLeg(out, file.morphology, &LegExtension::tibia_mm);
  out << YAML::EndMap;
  if (file.ground_height) {
    out << YAML::Key << "ground_height_mm" << YAML::Value;
    switch (file.ground_height->kind) {
      case GroundHeightRule::Kind::kThesis:
        out << "thesis";
        break;
      case GroundHeightRule::Kind::kDyret2019:
        out << "dyret2019";
        break;
      case GroundHeightRule::Kind::kFixed:
        emitNumber(out, file.ground_height->fixed_mm);
        break;
    }
  }
  if (file.provenance) {
    const Provenance& p = *file.provenance;
    out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
    if (!p.run.empty()) {
      out << YAML::Key << "run" << YAML::Value << YAML::DoubleQuoted << p.run;
    }
    if (p.individual) {
      out << YAML::Key << "individual" << YAML::Value << *p.individual;
    }
    if (p.generation) {
      out << YAML::Key << "generation" << YAML::Value << *p.generation;
    }
    if (!p.objectives.empty()) {
      out << YAML::Key << "objectives" << YAML::Value << YAML::BeginMap;
      for (const auto& [name, value] : p.objectives) {
        out << YAML::Key << name << YAML::Value;
        emitNumber(out, value);
      }
      out << YAML::EndMap;
    }
    if (!p.date.empty()) {
      out << YAML::Key << "date" << YAML::Value << YAML::DoubleQuoted << p.date;
    }
    if (!p.tool.empty()) {
      out << YAML::Key << "tool" << YAML::Value << YAML::DoubleQuoted << p.tool;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

nlohmann::ordered_json perLegJson(const Morphology& m, double LegExtension::*member) {
  if (m.isUniform()) {
    return m.leg(Leg::kFrontLeft).*member;
  }
  auto list = nlohmann::ordered_json::array();
  for (Leg leg : kAllLegs) {
    list.push_back(m.leg(leg).*member);
  }
  return list;
}

std::string formatJson(const GaitFile& file) {
  nlohmann::ordered_json json;
  json["format"] = kGaitFormatVersion;
  if (file.robot) {
    json["robot"] = *file.robot;
  }
  json["controller"] = std::string(controllerName(file.gait));
  nlohmann::ordered_json gait = nlohmann::ordered_json::object();
  const auto& fields = gaitFields(file.gait);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string key(fields[i].key);
    if (fields[i].component < 0) {
      gait[key] = gaitFieldValue(file.gait, i);
    } else if (fields[i].component == 0) {
      gait[key] = {gaitFieldValue(file.gait, i), gaitFieldValue(file.gait, i + 1),
                   gaitFieldValue(file.gait, i + 2)};
    }
  }
  json["gait"] = gait;
  json["morphology"] = {
      {"femur_extension_mm", perLegJson(file.morphology, &LegExtension::femur_mm)},
      {"tibia_extension_mm", perLegJson(file.morphology, &LegExtension::tibia_mm)}};
  if (file.ground_height) {
    switch (file.ground_height->kind) {
      case GroundHeightRule::Kind::kThesis:
        json["ground_height_mm"] = "thesis";
        break;
      case GroundHeightRule::Kind::kDyret2019:
        json["ground_height_mm"] = "dyret2019";
        break;
      case GroundHeightRule::Kind::kFixed:
        json["ground_height_mm"] = file.ground_height->fixed_mm;
        break;
    }
  }
  if (file.provenance) {
    const Provenance& p = *file.provenance;
    nlohmann::ordered_json provenance = nlohmann::ordered_json::object();
    if (!p.run.empty())
      provenance["run"] = p.run;
    if (p.individual)
      provenance["individual"] = *p.individual;
    if (p.generation)
      provenance["generation"] = *p.generation;
    if (!p.objectives.empty())
      provenance["objectives"] = p.objectives;
    if (!p.date.empty())
      provenance["date"] = p.date;
    if (!p.tool.empty())
      provenance["tool"] = p.tool;
    json["provenance"] = provenance;
  }
  return json.dump(2) + "\n";
}

}  // namespace

std::optional<GaitFormat> parseGaitFormat(const std::string& name) {
  if (name == "yaml")
    return GaitFormat::kYaml;
  if (name == "json")
    return GaitFormat::kJson;
  if (name == "dyret-ros")
    return GaitFormat::kDyretRos;
  return std::nullopt;
}

GaitFile parseGaitFile(const std::string& text, const std::string& source,
                       const MorphologyLimits& limits) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  if (document["gaitType"].IsDefined() && !document["format"].IsDefined()) {
    return readDyretRos(document, source, limits);
  }
  return readNativeGaitFile(document, source, limits);
}

GaitFile loadGaitFile(const std::filesystem::path& path, const MorphologyLimits& limits) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseGaitFile(*text, path.string(), limits);
}

std::string formatGaitFile(const GaitFile& file, GaitFormat format) {
  switch (format) {
    case GaitFormat::kYaml:
      return formatYaml(file);
    case GaitFormat::kJson:
      return formatJson(file);
    case GaitFormat::kDyretRos:
      return formatDyretRos(file);
  }
  return formatYaml(file);
}

void saveGaitFile(const GaitFile& file, const std::filesystem::path& path, GaitFormat format) {
  writeFileAtomically(path, formatGaitFile(file, format));
}

}  // namespace dyret
