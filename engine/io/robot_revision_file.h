#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/eval/robot_revision.h"

namespace dyret {

inline constexpr const char* kRobotRevisionFormatVersion = "dyret-robot/1";

/// The revision a command uses when none is named: the robot of today.
inline constexpr const char* kDefaultRobotRevision = "dyret-2019";

/// Reads a robot revision file:
///   format: dyret-robot/1
///   name: dyret-2018
///   urdf: dyret/dyret.urdf                    # relative to this file
///   servos: {coxa: MX-64AT, femur: MX-64AT, tibia: MX-64AT}   # MX-64AT, MX-64 or MX-106
///   femur_extension_mm: [0, 25]               # within the URDF's joint limits
///   tibia_extension_mm: [0, 95]
///   tall_fraction: 0.8                        # optional, 0.8
///   controller: {ground_height_mm: thesis, rear_leg_offset_mm: -30, control_rate_hz: 30}
///                                             # ground: thesis or dyret2019; optional
///                                             # fixed_lift_duration: 0.1 where the controller
///                                             # ignored the gait's lift duration
///   servo_p_gain: {protocol: 1, coxa: 86, femur: 32, tibia: 36}
///                                             # optional: the P gain registers the build's
///                                             # software wrote, in its servos' protocol
///                                             # (default: protocol 2, 1024, 844, 844)
///   sensors: {imu_hz: 100, imu_noise: 0.01745, mocap_hz: 100, foot_force_sensors: false,
///             terrain_camera: false}          # optional; each key optional (these values,
///                                             # the terrain sensors present by default)
///   description: "..."                         # optional, free text
/// The URDF is loaded to check the ranges against its joints.
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
RobotRevision loadRobotRevision(const std::filesystem::path& path);
/// The same from text; `directory` is where a relative `urdf:` is looked up.
RobotRevision parseRobotRevision(const std::string& text, const std::string& source,
                                 const std::filesystem::path& directory);

/// The bundled revisions' names (resources/robots/<name>.yaml).
std::vector<std::string> bundledRobotRevisions();

/// A bundled revision's name or the path of a revision file.
/// @throws ConfigError naming the option when it is neither, or the file's fault.
RobotRevision resolveRobotRevision(const std::string& name_or_path,
                                   const std::string& option_name = "--robot");

}  // namespace dyret
