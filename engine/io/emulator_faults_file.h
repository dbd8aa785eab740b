#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/hw/emulator_faults.h"

namespace dyret::hw {

/// Reads an emulator fault script:
///
///     format: dyret-emulator-faults/1
///     faults:
///       - {kind: fall, at_evaluation: 3}
///       - {kind: overheat, at_evaluation: 5, servo: 4, temperature_c: 75}
///       - {kind: link_drop, at_evaluation: 7, seconds: 3}
///       - {kind: stuck_actuator, at_evaluation: 9, actuator: 1}
///       - {kind: hardware_error, at_evaluation: 11, servo: 7, bits: 32}
///       - {kind: noise, at_evaluation: 13, seconds: 2}  # junk and flipped bytes on every port
///
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
std::vector<EmulatorFault> parseEmulatorFaults(const std::string& text, const std::string& source);
std::vector<EmulatorFault> loadEmulatorFaults(const std::filesystem::path& path);

}  // namespace dyret::hw
