#include "engine/io/robot_revision_file.h"

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "engine/core/content_digest.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"
#include "engine/model/urdf_loader.h"
#include "engine/sim/servo_model.h"

namespace dyret {

using io_detail::MapReader;

namespace {

const ServoSpec* readServo(MapReader& servos, const std::string& joint) {
  const std::string name = servos.string(joint);
  const ServoSpec* spec = findServoSpec(name);
  if (spec == nullptr) {
    servos.fail(joint, "'" + excerpt(name) + "' is not a servo this program models (MX-64AT, "
                       "MX-64, MX-106)");
  }
  return spec;
}

ExtensionRange readRange(MapReader& map, const std::string& key) {
  const YAML::Node node = map.require(key);
  if (!node.IsSequence() || node.size() != 2) {
    map.fail(key, "expected [min, max] in mm");
  }
  const ExtensionRange range{io_detail::readNumber(node[0], map.childPath(key), map.source()),
                             io_detail::readNumber(node[1], map.childPath(key), map.source())};
  if (range.min_mm < 0.0 || range.max_mm < range.min_mm || range.max_mm > 500.0) {
    map.fail(key, "[" + formatNumber(range.min_mm) + ", " + formatNumber(range.max_mm) +
                      "] is not a range 0 <= min <= max <= 500 mm");
  }
  return range;
}

GroundHeightRule readGroundRule(MapReader& controller) {
  const std::string rule = controller.string("ground_height_mm");
  if (rule == "thesis") {
    return GroundHeightRule::thesis();
  }
  if (rule == "dyret2019") {
    return GroundHeightRule::dyret2019();
  }
  controller.fail("ground_height_mm", "expected thesis or dyret2019, got '" + excerpt(rule) + "'");
}

void checkWithin(MapReader& map, const std::string& key, const ExtensionRange& range,
                 const ExtensionRange& urdf, const std::string& urdf_path) {
  if (range.min_mm < urdf.min_mm - 1e-9 || range.max_mm > urdf.max_mm + 1e-9) {
    map.fail(key, "[" + formatNumber(range.min_mm) + ", " + formatNumber(range.max_mm) +
                      "] mm is outside the URDF's [" + formatNumber(urdf.min_mm) + ", " +
                      formatNumber(urdf.max_mm) + "] (" + urdf_path + ")");
  }
}

// `servo_p_gain: {protocol: 1 | 2, coxa: P, femur: P, tibia: P}`, the registers as the build's
// software wrote them; returned in Protocol 2.0 units.
std::array<double, 3> readServoPGains(MapReader& gains) {
  gains.allowOnly({"protocol", "coxa", "femur", "tibia"});
  const std::int64_t protocol = gains.integer("protocol");
  if (protocol != 1 && protocol != 2) {
    gains.fail("protocol", "expected 1 (P Gain, register 28) or 2 (Position P Gain, 84)");
  }
  const double most = protocol == 1 ? 254.0 : 16383.0;
  std::array<double, 3> p2{};
  const char* joints[] = {"coxa", "femur", "tibia"};
  for (std::size_t j = 0; j < 3; ++j) {
    const double p = gains.number(joints[j]);
    if (!(p >= 0.0 && p <= most && p == std::floor(p))) {
      gains.fail(joints[j], formatNumber(p) + " is not a register value 0.." + formatNumber(most));
    }
    p2[j] = protocol == 1 ? protocol2PGainFromProtocol1(p) : p;
  }
  gains.finish();
  return p2;
}

// `sensors: {imu_hz, imu_noise, mocap_hz, foot_force_sensors, terrain_camera}`, all optional.
RobotSensors readSensors(MapReader& map) {
  map.allowOnly({"imu_hz", "imu_noise", "mocap_hz", "foot_force_sensors", "terrain_camera"});
  RobotSensors sensors;
  const auto rate = [&map](const char* key, double fallback) {
    const double hz = map.optionalNumber(key).value_or(fallback);
    if (!(hz >= 1.0 && hz <= 1000.0)) {
      map.fail(key, formatNumber(hz) + " is outside [1, 1000] Hz");
    }
    return hz;
  };
  sensors.imu_rate_hz = rate("imu_hz", sensors.imu_rate_hz);
  sensors.mocap_rate_hz = rate("mocap_hz", sensors.mocap_rate_hz);
  sensors.imu_noise_sigma = map.optionalNumber("imu_noise").value_or(sensors.imu_noise_sigma);
  if (!(sensors.imu_noise_sigma >= 0.0 && sensors.imu_noise_sigma <= 1.0)) {
    map.fail("imu_noise", formatNumber(sensors.imu_noise_sigma) + " is outside [0, 1]");
  }
  sensors.foot_force_sensors = map.optionalBool("foot_force_sensors").value_or(true);
  sensors.terrain_camera = map.optionalBool("terrain_camera").value_or(true);
  map.finish();
  return sensors;
}

}  // namespace

RobotRevision parseRobotRevision(const std::string& text, const std::string& source,
                                 const std::filesystem::path& directory) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  MapReader map(document, "", source);
  map.allowOnly({"format", "name", "description", "urdf", "servos", "femur_extension_mm",
                 "tibia_extension_mm", "tall_fraction", "controller", "servo_p_gain", "sensors"});
  const std::string format = map.string("format");
  if (format != kRobotRevisionFormatVersion) {
    map.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                           kRobotRevisionFormatVersion + ")");
  }
  RobotRevision revision;
  revision.name = map.string("name");
  if (revision.name.empty() || revision.name.size() > 64) {
    map.fail("name", "expected a short name");
  }
  map.optionalString("description");
  const std::filesystem::path urdf = map.string("urdf");
  revision.urdf = urdf.is_absolute() ? urdf : directory / urdf;

  MapReader servos(map.require("servos"), "servos", source);
  servos.allowOnly({"coxa", "femur", "tibia"});
  revision.servos = {readServo(servos, "coxa"), readServo(servos, "femur"),
                     readServo(servos, "tibia")};
  servos.finish();
  if (map.has("sensors")) {
    MapReader sensors(map.require("sensors"), "sensors", source);
    revision.sensors = readSensors(sensors);
  }
  if (map.has("servo_p_gain")) {
    MapReader gains(map.require("servo_p_gain"), "servo_p_gain", source);
    revision.servo_p_gains = readServoPGains(gains);
  }

  revision.limits.femur = readRange(map, "femur_extension_mm");
  revision.limits.tibia = readRange(map, "tibia_extension_mm");
  revision.tall_fraction = map.optionalNumber("tall_fraction").value_or(0.8);
  if (!(revision.tall_fraction >= 0.0 && revision.tall_fraction <= 1.0)) {
    map.fail("tall_fraction", formatNumber(revision.tall_fraction) + " is outside [0, 1]");
  }

  MapReader controller(map.require("controller"), "controller", source);
  controller.allowOnly(
      {"ground_height_mm", "rear_leg_offset_mm", "control_rate_hz", "fixed_lift_duration"});
  revision.rules.ground = readGroundRule(controller);
  revision.rules.rear_leg_offset_mm = controller.number("rear_leg_offset_mm");
  if (std::abs(revision.rules.rear_leg_offset_mm) > 100.0) {
    controller.fail("rear_leg_offset_mm",
                    formatNumber(revision.rules.rear_leg_offset_mm) + " is outside [-100, 100] mm");
  }
  revision.rules.fixed_lift_duration = controller.optionalNumber("fixed_lift_duration");
  if (revision.rules.fixed_lift_duration &&
      !(*revision.rules.fixed_lift_duration > 0.0 && *revision.rules.fixed_lift_duration < 0.5)) {
    controller.fail("fixed_lift_duration",
                    formatNumber(*revision.rules.fixed_lift_duration) + " is outside (0, 0.5)");
  }
  revision.control_rate_hz = controller.number("control_rate_hz");
  if (!(revision.control_rate_hz >= 10.0 && revision.control_rate_hz <= 1000.0)) {
    controller.fail("control_rate_hz",
                    formatNumber(revision.control_rate_hz) + " is outside [10, 1000] Hz");
  }
  controller.finish();
  map.finish();

  // The ranges must be ones the model can build.
  // Read once: for the model, and for the digest below.
  const std::optional<std::string> urdf_text = readWholeFile(revision.urdf);
  RobotModel model = [&] {
    try {
      if (!urdf_text) {
        throw ModelError(revision.urdf.string() + ": no such file or not readable");
      }
      return parseRobotModel(*urdf_text, revision.urdf.string());
    } catch (const Error& error) {
      map.fail("urdf", error.what());
    }
  }();
  const MorphologyLimits urdf_limits = MorphologyLimits::fromModel(model);
  checkWithin(map, "femur_extension_mm", revision.limits.femur, urdf_limits.femur,
              revision.urdf.string());
  checkWithin(map, "tibia_extension_mm", revision.limits.tibia, urdf_limits.tibia,
              revision.urdf.string());
  // What the file says (re-emitted, so that its comments and layout do not count) and the URDF.
  revision.digest = contentDigest(YAML::Dump(document) + '\n' + *urdf_text);
  return revision;
}

RobotRevision loadRobotRevision(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseRobotRevision(*text, path.string(), path.parent_path());
}

std::vector<std::string> bundledRobotRevisions() {
  return {"dyret-2018", "dyret-2019"};
}

RobotRevision resolveRobotRevision(const std::string& name_or_path,
                                   const std::string& option_name) {
  for (const std::string& name : bundledRobotRevisions()) {
    if (name_or_path == name) {
      return loadRobotRevision(resourceDir() / "robots" / (name + ".yaml"));
    }
  }
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_path, error)) {
    return loadRobotRevision(name_or_path);
  }
  throw ConfigError(option_name + ": '" + excerpt(name_or_path) +
                    "' is neither a robot revision (dyret-2018, dyret-2019) nor a revision file");
}

}  // namespace dyret
