#pragma once

#include <filesystem>
#include <string>

#include "engine/eval/calibration.h"

namespace dyret {

inline constexpr const char* kCalibrationFormatVersion = "dyret-calibration/1";

/// Reads a calibration:
///   format: dyret-calibration/1
///   robot: dyret-2018                     # the revision it was fitted on
///   fitted_on: p2-measured.yaml           # optional
///   surfaces:                             # optional, by surface name
///     lab-carpet: {friction: 0.55, contact_stiffness_n_per_m: 21000}
///   sim: {servo_backlash_rad: 0.004, servo_friction_nm: 0.1}   # optional, each key too
///   (and `servo_rotor_inertia: true` when it was fitted with the rotors in the joints)
/// Ranges: friction 0.01-3, contact stiffness 1e2-1e8 N/m, backlash 0-0.1 rad, gear friction
/// 0-5 N m.
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
Calibration parseCalibration(const std::string& text, const std::string& source);
Calibration loadCalibration(const std::filesystem::path& path);

/// A calibration fitted on one robot revision does not describe another.
/// @throws ConfigError "<source>: fitted on <robot>, not on <robot_name>"
void checkCalibrationRobot(const Calibration& calibration, const std::string& robot_name,
                           const std::string& source);

/// The file's text (every value exactly).
std::string formatCalibration(const Calibration& calibration);
/// @throws ConfigError when the file cannot be written.
void saveCalibration(const Calibration& calibration, const std::filesystem::path& path);

}  // namespace dyret
