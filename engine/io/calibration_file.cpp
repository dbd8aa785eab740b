#include "engine/io/calibration_file.h"

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"

namespace dyret {

using io_detail::MapReader;

namespace {

std::optional<double> numberIn(MapReader& map, const std::string& key, double min, double max) {
  const auto value = map.optionalNumber(key);
  if (value && (*value < min || *value > max)) {
    map.fail(key, formatNumber(*value) + " is outside [" + formatNumber(min) + ", " +
                      formatNumber(max) + "]");
  }
  return value;
}

}  // namespace

void checkCalibrationRobot(const Calibration& calibration, const std::string& robot_name,
                           const std::string& source) {
  if (calibration.robot != robot_name) {
    throw ConfigError(source + ": robot: fitted on " + calibration.robot + ", not on " +
                      robot_name + " (calibrate on this robot's measurements)");
  }
}

Calibration parseCalibration(const std::string& text, const std::string& source) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  MapReader root(document, "", source);
  root.allowOnly({"format", "robot", "fitted_on", "surfaces", "sim"});
  const std::string format = root.string("format");
  if (format != kCalibrationFormatVersion) {
    root.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                            kCalibrationFormatVersion + ")");
  }
  Calibration c;
  c.robot = root.string("robot");
  c.fitted_on = root.optionalString("fitted_on").value_or("");
  if (const YAML::Node surfaces = root.optional("surfaces"); surfaces.IsDefined()) {
    if (!surfaces.IsMap()) {
      root.fail("surfaces", "expected a map of surface names");
    }
    for (const auto& entry : surfaces) {
      const std::string name = io_detail::readString(entry.first, "surfaces", source);
      MapReader surface(entry.second, "surfaces." + name, source);
      surface.allowOnly({"friction", "contact_stiffness_n_per_m"});
      SurfaceCalibration& s = c.surfaces[name];
      s.friction = numberIn(surface, "friction", 0.01, 3.0);
      s.contact_stiffness_n_per_m = numberIn(surface, "contact_stiffness_n_per_m", 1e2, 1e8);
      surface.finish();
    }
  }
  if (const YAML::Node sim = root.optional("sim"); sim.IsDefined()) {
    MapReader settings(sim, "sim", source);
    settings.allowOnly({"servo_backlash_rad", "servo_friction_nm", "servo_rotor_inertia"});
    c.servo_backlash_rad = numberIn(settings, "servo_backlash_rad", 0.0, 0.1);
    c.servo_friction_nm = numberIn(settings, "servo_friction_nm", 0.0, 5.0);
    c.servo_rotor_inertia = settings.optionalBool("servo_rotor_inertia");
    settings.finish();
  }
  root.finish();
  return c;
}

Calibration loadCalibration(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseCalibration(*text, path.string());
}

std::string formatCalibration(const Calibration& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCalibrationFormatVersion;
  out << YAML::Key << "robot" << YAML::Value << YAML::DoubleQuoted << c.robot;
  if (!c.fitted_on.empty()) {
    out << YAML::Key << "fitted_on" << YAML::Value << YAML::DoubleQuoted << c.fitted_on;
  }
  if (!c.surfaces.empty()) {
    out << YAML::Key << "surfaces" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, s] : c.surfaces) {
      out << YAML::Key << YAML::DoubleQuoted << name << YAML::Value << YAML::Flow
          << YAML::BeginMap;
      if (s.friction) {
        out << YAML::Key << "friction" << YAML::Value << formatNumber(*s.friction);
      }
      if (s.contact_stiffness_n_per_m) {
        out << YAML::Key << "contact_stiffness_n_per_m" << YAML::Value
            << formatNumber(*s.contact_stiffness_n_per_m);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (c.servo_backlash_rad || c.servo_friction_nm || c.servo_rotor_inertia) {
    out << YAML::Key << "sim" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (c.servo_backlash_rad) {
      out << YAML::Key << "servo_backlash_rad" << YAML::Value
          << formatNumber(*c.servo_backlash_rad);
    }
    if (c.servo_friction_nm) {
      out << YAML::Key << "servo_friction_nm" << YAML::Value << formatNumber(*c.servo_friction_nm);
    }
    if (c.servo_rotor_inertia) {
      out << YAML::Key << "servo_rotor_inertia" << YAML::Value << *c.servo_rotor_inertia;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveCalibration(const Calibration& calibration, const std::filesystem::path& path) {
  writeFileAtomically(path, formatCalibration(calibration));
}

}  // namespace dyret
