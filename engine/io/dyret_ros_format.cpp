#include "engine/io/dyret_ros_format.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <utility>
#include <vector>

#include "engine/core/format.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/dyret_ros_reader.h"
#include "engine/io/strict_yaml.h"

namespace dyret {

namespace {

constexpr const char* kHighLevelType = "highLevelSplineGait";
constexpr const char* kVariableComplexityType = "lowLevelSplineGait";
/// The robot's controller only logs it; 0.5 is its default.
constexpr double kDefaultDifficultyFactor = 0.5;

/// The controller's parameter names paired with our values, in the controller's order.
std::vector<std::pair<std::string, double>> rosParameters(const GaitParams& gait) {
  if (const auto* g = std::get_if<HighLevelGait>(&gait)) {
    return {{"stepLength", g->step_length_mm},         {"stepHeight", g->step_height_mm},
            {"smoothing", g->step_smoothing_mm},       {"frequency", g->frequency_hz},
            {"liftDuration", g->lift_duration},        {"wagPhase", g->wag_phase},
            {"wagAmplitude_x", g->wag_amplitude_x_mm}, {"wagAmplitude_y", g->wag_amplitude_y_mm}};
  }
  const auto& g = std::get<VariableComplexityGait>(gait);
  return {{"p0_x", 0.0},
          {"p0_y", g.ground_front_y_mm},
          {"p1_x", 0.0},
          {"p1_y", g.ground_back_y_mm},
          {"p2_x", g.air1_mm.x()},
          {"p2_y", g.air1_mm.y()},
          {"p2_z", g.air1_mm.z()},
          {"p3_x", g.air2_mm.x()},
          {"p3_y", g.air2_mm.y()},
          {"p3_z", g.air2_mm.z()},
          {"p4_x", g.air3_mm.x()},
          {"p4_y", g.air3_mm.y()},
          {"p4_z", g.air3_mm.z()},
          {"liftDuration", g.lift_duration},
          {"frequency", g.frequency_hz},
          {"wagPhase", g.wag_phase},
          {"wagAmplitude_x", g.wag_amplitude_x_mm},
          {"wagAmplitude_y", g.wag_amplitude_y_mm},
          {"difficultyFactor", kDefaultDifficultyFactor},
          {"splineScalingFactor", g.spline_scaling}};
}

/// Our field key for each controller parameter name (component for point coordinates).
struct FieldRef {
  std::string key;
  int component;
};
const std::map<std::string, FieldRef>& rosToField(bool high_level) {
  static const std::map<std::string, FieldRef> kHigh = {
      {"stepLength", {"step_length_mm", -1}},
      {"stepHeight", {"step_height_mm", -1}},
      {"smoothing", {"step_smoothing_mm", -1}},
      {"frequency", {"frequency_hz", -1}},
      {"liftDuration", {"lift_duration", -1}},
      {"wagPhase", {"wag_phase", -1}},
      {"wagAmplitude_x", {"wag_amplitude_x_mm", -1}},
      {"wagAmplitude_y", {"wag_amplitude_y_mm", -1}}};
  static const std::map<std::string, FieldRef> kLow = {
      {"p0_y", {"ground_front_y_mm", -1}},
      {"p1_y", {"ground_back_y_mm", -1}},
      {"p2_x", {"air1_mm", 0}},
      {"p2_y", {"air1_mm", 1}},
      {"p2_z", {"air1_mm", 2}},
      {"p3_x", {"air2_mm", 0}},
      {"p3_y", {"air2_mm", 1}},
      {"p3_z", {"air2_mm", 2}},
      {"p4_x", {"air3_mm", 0}},
      {"p4_y", {"air3_mm", 1}},
      {"p4_z", {"air3_mm", 2}},
      {"liftDuration", {"lift_duration", -1}},
      {"frequency", {"frequency_hz", -1}},
      {"wagPhase", {"wag_phase", -1}},
      {"wagAmplitude_x", {"wag_amplitude_x_mm", -1}},
      {"wagAmplitude_y", {"wag_amplitude_y_mm", -1}},
      {"splineScalingFactor", {"spline_scaling", -1}}};
  return high_level ? kHigh : kLow;
}

void emitLengths(YAML::Emitter& out, const Morphology& m, double LegExtension::*member) {
  out << YAML::Flow << YAML::BeginSeq;
  if (m.isUniform()) {
    out << formatNumber(m.leg(Leg::kFrontLeft).*member);
  } else {
    for (Leg leg : kAllLegs) {
      out << formatNumber(m.leg(leg).*member);
    }
  }
  out << YAML::EndSeq;
}

std::vector<double> readLengths(io_detail::MapReader& map, const std::string& key) {
  const auto values = io_detail::readNumberList(map.require(key), map.childPath(key), map.source());
  if (values.size() != 1 && values.size() != 4) {
    map.fail(key, "expected 1 value (all legs) or 4 (FL, FR, BR, BL), got " +
                      std::to_string(values.size()));
  }
  return values;
}

}  // namespace

std::string formatDyretRos(const GaitFile& file) {
  const bool high = std::holds_alternative<HighLevelGait>(file.gait);
  const auto parameters = rosParameters(file.gait);
  YAML::Emitter out;
  out << YAML::Comment(
      "DyRET gait configuration (dyret_controller ConfigureGait). The ground height is not part "
      "of it: the robot's controller applies its own rule.");
  out << YAML::BeginMap;
  out << YAML::Key << "gaitType" << YAML::Value
      << (high ? kHighLevelType : kVariableComplexityType);
  out << YAML::Key << "liveUpdate" << YAML::Value << false;
  out << YAML::Key << "directionForward" << YAML::Value << true;
  out << YAML::Key << "prepareForGait" << YAML::Value << true;
  out << YAML::Key << "gaitParameterName" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& [name, value] : parameters) {
    out << name;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "gaitParameterValue" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& [name, value] : parameters) {
    out << formatNumber(value);
  }
  out << YAML::EndSeq;
  out << YAML::Key << "femurLengths" << YAML::Value;
  emitLengths(out, file.morphology, &LegExtension::femur_mm);
  out << YAML::Key << "tibiaLengths" << YAML::Value;
  emitLengths(out, file.morphology, &LegExtension::tibia_mm);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

GaitFile readDyretRos(const YAML::Node& document, const std::string& source,
                      const MorphologyLimits& limits) {
  io_detail::MapReader root(document, "", source);
  const std::string type = root.string("gaitType");
  if (type != kHighLevelType && type != kVariableComplexityType) {
    root.fail("gaitType", "unsupported gaitType '" + type + "' (expected " + kHighLevelType +
                              " or " + kVariableComplexityType + ")");
  }
  const bool high = type == kHighLevelType;
  root.optionalBool("liveUpdate");
  root.optionalBool("directionForward");
  root.optionalBool("prepareForGait");
  root.optionalString("logFilePath");

  const YAML::Node names = root.require("gaitParameterName");
  if (!names.IsSequence()) {
    root.fail("gaitParameterName", "expected a list of names");
  }
  const auto values =
      io_detail::readNumberList(root.require("gaitParameterValue"), "gaitParameterValue", source);
  if (names.size() != values.size()) {
    root.fail("gaitParameterValue", "has " + std::to_string(values.size()) + " values for " +
                                        std::to_string(names.size()) + " names");
  }

  GaitFile file;
  file.gait = high ? GaitParams{HighLevelGait{}} : GaitParams{VariableComplexityGait{}};
  const auto& fields = gaitFields(file.gait);
  const auto& mapping = rosToField(high);
  std::map<std::string, bool> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string path = "gaitParameterName[" + std::to_string(i) + "]";
    const std::string name = io_detail::readString(names[i], path, source);
    if (seen[name]) {
      io_detail::failAt(source, names[i], path, "parameter '" + name + "' appears twice");
    }
    seen[name] = true;
    const double value = values[i];
    if (!high && (name == "p0_x" || name == "p1_x")) {
      if (value != 0.0) {
        io_detail::failAt(source, names[i], name,
                          "ground points must be at x = 0 (the controller ignores it)");
      }
      continue;
    }
    if (!high && name == "difficultyFactor") {
      if (value < 0.0 || value > 1.0) {
        io_detail::failAt(source, names[i], name, formatNumber(value) + " is outside [0, 1]");
      }
      continue;
    }
    const auto ref = mapping.find(name);
    if (ref == mapping.end()) {
      io_detail::failAt(source, names[i], path, "unknown " + type + " parameter '" + name + "'");
    }
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (fields[f].key == ref->second.key && fields[f].component == ref->second.component) {
        if (value < fields[f].min || value > fields[f].max) {
          io_detail::failAt(source, names[i], name,
                            formatNumber(value) + " is outside [" + formatNumber(fields[f].min) +
                                ", " + formatNumber(fields[f].max) + "]");
        }
        setGaitFieldValue(file.gait, f, value);
      }
    }
  }
  for (const auto& [name, ref] : mapping) {
    if (!seen[name] && name != "splineScalingFactor") {
      root.fail("gaitParameterName", "parameter '" + name + "' is missing");
    }
  }

  const auto femur = readLengths(root, "femurLengths");
  const auto tibia = readLengths(root, "tibiaLengths");
  root.finish();
  std::array<LegExtension, 4> legs;
  for (int i = 0; i < 4; ++i) {
    legs[i] = LegExtension{femur[femur.size() == 1 ? 0 : i], tibia[tibia.size() == 1 ? 0 : i]};
    for (const auto& [value, range, key] :
         {std::tuple{legs[i].femur_mm, limits.femur, "femurLengths"},
          std::tuple{legs[i].tibia_mm, limits.tibia, "tibiaLengths"}}) {
      if (value < range.min_mm || value > range.max_mm) {
        root.fail(key, formatNumber(value) + " mm is outside the joint limits [" +
                           formatNumber(range.min_mm) + ", " + formatNumber(range.max_mm) + "] mm");
      }
    }
  }
  file.morphology = Morphology::perLeg(legs, limits);
  return file;
}

}  // namespace dyret
