#include "engine/io/surface_file.h"

#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"

namespace dyret {

namespace {

double inRange(io_detail::MapReader& map, const std::string& key, std::optional<double> value,
               double fallback, double min, double max) {
  const double v = value.value_or(fallback);
  if (v < min || v > max) {
    map.fail(key, formatNumber(v) + " is outside [" + formatNumber(min) + ", " + formatNumber(max) +
                      "]");
  }
  return v;
}

}  // namespace

Surface parseSurfaceFile(const std::string& text, const std::string& source) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  io_detail::MapReader map(document, "", source);
  map.allowOnly({"format", "name", "friction", "contact_stiffness_n_per_m",
                 "contact_damping_n_s_per_m", "restitution", "roughness_rms_m",
                 "roughness_wavelength_m"});
  const std::string format = map.string("format");
  if (format != kSurfaceFormatVersion) {
    map.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                           kSurfaceFormatVersion + ")");
  }
  Surface s;
  s.name = map.string("name");
  s.friction = inRange(map, "friction", map.number("friction"), 1.0, 0.01, 3.0);
  s.contact_stiffness_n_per_m = inRange(map, "contact_stiffness_n_per_m",
                                        map.number("contact_stiffness_n_per_m"), 0, 1e2, 1e8);
  s.contact_damping_n_s_per_m =
      inRange(map, "contact_damping_n_s_per_m", map.number("contact_damping_n_s_per_m"), 0, 0, 1e6);
  s.restitution = inRange(map, "restitution", map.optionalNumber("restitution"), 0.0, 0.0, 1.0);
  s.roughness_rms_m =
      inRange(map, "roughness_rms_m", map.optionalNumber("roughness_rms_m"), 0.0, 0.0, 0.05);
  s.roughness_wavelength_m = inRange(map, "roughness_wavelength_m",
                                     map.optionalNumber("roughness_wavelength_m"), 0.1, 0.02, 2.0);
  map.finish();
  return s;
}

Surface loadSurfaceFile(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseSurfaceFile(*text, path.string());
}

Surface resolveSurface(const std::string& name_or_path, const std::string& option_name) {
  if (const auto preset = findSurfacePreset(name_or_path)) {
    return *preset;
  }
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_path, error)) {
    return loadSurfaceFile(name_or_path);
  }
  throw ConfigError(option_name + ": '" + excerpt(name_or_path) + "' is neither a surface (" +
                    surfacePresetNames() + ") nor a surface file");
}

}  // namespace dyret
