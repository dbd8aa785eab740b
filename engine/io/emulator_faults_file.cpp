#include "engine/io/emulator_faults_file.h"

#include "engine/core/error.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"

namespace dyret::hw {

std::string faultKindName(EmulatorFault::Kind kind) {
  switch (kind) {
    case EmulatorFault::Kind::kFall:
      return "fall";
    case EmulatorFault::Kind::kOverheat:
      return "overheat";
    case EmulatorFault::Kind::kLinkDrop:
      return "link_drop";
    case EmulatorFault::Kind::kStuckActuator:
      return "stuck_actuator";
    case EmulatorFault::Kind::kHardwareError:
      return "hardware_error";
    case EmulatorFault::Kind::kNoise:
      return "noise";
  }
  return "?";
}

std::vector<EmulatorFault> parseEmulatorFaults(const std::string& text, const std::string& source) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  io_detail::MapReader root(document, "", source);
  root.allowOnly({"format", "faults"});
  if (root.string("format") != "dyret-emulator-faults/1") {
    root.fail("format", "expected dyret-emulator-faults/1");
  }
  std::vector<EmulatorFault> faults;
  const YAML::Node list = root.optional("faults");
  if (list.IsDefined() && !list.IsNull()) {
    if (!list.IsSequence()) {
      root.fail("faults", "expected a list of faults");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      io_detail::MapReader item(list[i], "faults[" + std::to_string(i) + "]", source);
      item.allowOnly(
          {"kind", "at_evaluation", "servo", "temperature_c", "seconds", "actuator", "bits"});
      EmulatorFault f;
      const std::string kind = item.string("kind");
      bool known = false;
      for (auto k : {EmulatorFault::Kind::kFall, EmulatorFault::Kind::kOverheat,
                     EmulatorFault::Kind::kLinkDrop, EmulatorFault::Kind::kStuckActuator,
                     EmulatorFault::Kind::kHardwareError, EmulatorFault::Kind::kNoise}) {
        if (faultKindName(k) == kind) {
          f.kind = k;
          known = true;
        }
      }
      if (!known) {
        item.fail("kind", "'" + excerpt(kind) +
                              "' is not one of fall, overheat, link_drop, stuck_actuator, "
                              "hardware_error, noise");
      }
      const auto integerIn = [&item](const char* key, std::int64_t fallback, std::int64_t lo,
                                     std::int64_t hi) {
        if (!item.has(key))
          return fallback;
        const std::int64_t v = item.integer(key);
        if (v < lo || v > hi) {
          item.fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
        }
        return v;
      };
      f.at_evaluation = int(integerIn("at_evaluation", 1, 1, 1000000));
      f.servo = int(integerIn("servo", f.servo, 0, 11));
      f.actuator = int(integerIn("actuator", f.actuator, 0, 7));
      f.bits = std::uint8_t(integerIn("bits", f.bits, 1, 255));
      if (auto t = item.optionalNumber("temperature_c")) {
        if (*t <= 0 || *t > 150)
          item.fail("temperature_c", "must be in 0..150");
        f.temperature_c = *t;
      }
      if (auto s = item.optionalNumber("seconds")) {
        if (*s <= 0 || *s > 600)
          item.fail("seconds", "must be in 0..600");
        f.seconds = *s;
      }
      item.finish();
      faults.push_back(f);
    }
  }
  root.finish();
  return faults;
}

std::vector<EmulatorFault> loadEmulatorFaults(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseEmulatorFaults(*text, path.string());
}

}  // namespace dyret::hw
