#pragma once

#include <filesystem>
#include <string>

#include "engine/eval/measured_walks.h"

namespace dyret {

inline constexpr const char* kMeasurementsFormatVersion = "dyret-measurements/1";

/// Reads measured walks:
///   format: dyret-measurements/1
///   source: "paper P2, Table 2"
///   robot: dyret-2018                  # a bundled revision or a revision file
///   protocol: p3                       # p1, p3, p4 or final
///   cells:
///     - {condition: "lab carpet, 15 V", label: "short, base", gait: ../gaits/p2-base.yaml,
///        morphology: short, voltage: 15, surface: lab-carpet, n: 10, mean: 3.252,
///        min: 3.161, max: 3.319}
/// Paths (gait, robot and surface files) are relative to the measurements file; morphology is
/// short, tall or F,T as on the command line; min <= mean <= max.
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
MeasuredWalks loadMeasurements(const std::filesystem::path& path);

}  // namespace dyret
