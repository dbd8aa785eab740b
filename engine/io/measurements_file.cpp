#include "engine/io/measurements_file.h"

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/eval/protocol.h"
#include "engine/io/gait_file.h"
#include "engine/io/gait_robot.h"
#include "engine/io/morphology_option.h"
#include "engine/io/robot_revision_file.h"
#include "engine/io/strict_yaml.h"
#include "engine/io/surface_file.h"
#include "engine/model/supply_voltage.h"

namespace dyret {

using io_detail::MapReader;

namespace {

std::filesystem::path beside(const std::filesystem::path& directory, const std::string& name) {
  const std::filesystem::path path(name);
  return path.is_absolute() ? path : directory / path;
}

/// Runs `read`; a ConfigError from a file it opens is reported at `key` of `map`.
template <typename Read>
auto atKey(MapReader& map, const std::string& key, Read read) {
  try {
    return read();
  } catch (const ConfigError& error) {
    map.fail(key, error.what());
  }
}

double speedIn(MapReader& cell, const std::string& key) {
  const double v = cell.number(key);
  if (v < 0.0 || v > 100.0) {
    cell.fail(key, formatNumber(v) + " is outside [0, 100] m/min");
  }
  return v;
}

MeasuredCell readCell(MapReader& cell, const MeasuredWalks& walks,
                      const std::filesystem::path& directory) {
  cell.allowOnly({"condition", "label", "gait", "morphology", "voltage", "surface", "n", "mean",
                  "min", "max", "source"});
  MeasuredCell c;
  c.condition = cell.string("condition");
  c.label = cell.string("label");
  c.gait_file = cell.string("gait");
  const std::filesystem::path gait_path = beside(directory, c.gait_file);
  const GaitFile gait = atKey(cell, "gait", [&] { return loadGaitFile(gait_path); });
  const std::string morphology = cell.optionalString("morphology").value_or("");
  const Morphology body =
      morphology.empty()
          ? atKey(cell, "gait", [&] { return gaitMorphologyOn(walks.robot, gait, gait_path); })
          : atKey(cell, "morphology",
                  [&] { return parseMorphologyOption(morphology, walks.robot.limits, "morphology"); });
  c.candidate = walks.robot.candidate(gait.gait, body, gait.ground_height);
  c.voltage_v = cell.number("voltage");
  if (c.voltage_v < kMinSupplyV || c.voltage_v > kMaxSupplyV) {
    cell.fail("voltage", formatNumber(c.voltage_v) + " is outside [" + formatNumber(kMinSupplyV) +
                             ", " + formatNumber(kMaxSupplyV) + "] V");
  }
  const std::string surface = cell.string("surface");
  c.surface = atKey(cell, "surface", [&] {
    const auto file = beside(directory, surface);
    return findSurfacePreset(surface) ? *findSurfacePreset(surface)
                                      : resolveSurface(file.string(), "surface");
  });
  const std::int64_t n = cell.integer("n");
  if (n < 1 || n > 10000) {
    cell.fail("n", std::to_string(n) + " is outside [1, 10000]");
  }
  c.n = static_cast<int>(n);
  c.mean_m_per_min = speedIn(cell, "mean");
  c.min_m_per_min = speedIn(cell, "min");
  c.max_m_per_min = speedIn(cell, "max");
  if (!(c.min_m_per_min <= c.mean_m_per_min && c.mean_m_per_min <= c.max_m_per_min)) {
    cell.fail("mean", "expected min <= mean <= max, got " + formatNumber(c.min_m_per_min) + ", " +
                          formatNumber(c.mean_m_per_min) + ", " + formatNumber(c.max_m_per_min));
  }
  cell.optionalString("source");
  cell.finish();
  return c;
}

}  // namespace

MeasuredWalks loadMeasurements(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  const std::string source = path.string();
  const std::filesystem::path directory = path.parent_path();
  const YAML::Node document = io_detail::loadDocument(*text, source);
  MapReader root(document, "", source);
  root.allowOnly({"format", "source", "robot", "protocol", "cells"});
  const std::string format = root.string("format");
  if (format != kMeasurementsFormatVersion) {
    root.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                            kMeasurementsFormatVersion + ")");
  }
  MeasuredWalks walks;
  walks.source = root.optionalString("source").value_or("");
  const std::string robot = root.string("robot");
  walks.robot = atKey(root, "robot", [&] {
    const auto file = beside(directory, robot);
    std::error_code error;
    return resolveRobotRevision(std::filesystem::is_regular_file(file, error) ? file.string() : robot,
                                "robot");
  });
  walks.protocol = root.optionalString("protocol").value_or("p3");
  if (!findProtocol(walks.protocol)) {
    root.fail("protocol", "'" + excerpt(walks.protocol) + "' is not p1, p3, p4 or final");
  }
  const YAML::Node cells = root.require("cells");
  if (!cells.IsSequence() || cells.size() == 0 || cells.size() > 1000) {
    root.fail("cells", "expected a list of 1 to 1000 measured cells");
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    MapReader cell(cells[i], "cells[" + std::to_string(i) + "]", source);
    walks.cells.push_back(readCell(cell, walks, directory));
  }
  root.finish();
  return walks;
}

}  // namespace dyret
