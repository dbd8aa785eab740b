#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "engine/gait/candidate.h"
#include "engine/gait/controller_rules.h"
#include "engine/model/dyret_servo_gains.h"
#include "engine/model/morphology.h"
#include "engine/model/servo_spec.h"
#include "engine/sim/sim_config.h"

namespace dyret {

/// One build of the robot as an experiment used it: its URDF, the servo of each joint, the
/// leg-length ranges, the controller's rules. Read from a revision file (io/robot_revision_file);
/// the default-constructed value is the library's built-in robot (the bundled URDF, dyret-2019's
/// servos and ranges, the thesis' ground rule, no rear-leg offset), which is no real revision:
/// commands always name one.
/// What a build could sense. The IMU and the motion capture are simulated at these rates on every
/// build; the terrain sensors (foot force sensors and the depth camera, P5-P6) only where it had
/// them.
struct RobotSensors {
  double imu_rate_hz{100.0};
  double imu_noise_sigma{0.01745};  ///< on every IMU channel (rad, rad/s, m/s^2)
  double mocap_rate_hz{100.0};
  bool foot_force_sensors{true};
  bool terrain_camera{true};
  bool operator==(const RobotSensors&) const = default;
  /// Both terrain sensors, which sensing the terrain needs.
  bool sensesTerrain() const { return foot_force_sensors && terrain_camera; }
};

struct RobotRevision {
  std::string name{"built-in"};
  std::filesystem::path urdf;  ///< empty: the bundled URDF
  LegServos servos{kDyret2019Servos};
  MorphologyLimits limits;   ///< the leg extensions this build allows (within the URDF's)
  double tall_fraction{0.8};  ///< "tall": this fraction of both ranges (the thesis' 80 %)
  ControllerRules rules;
  double control_rate_hz{50.0};  ///< how often the controller sends a pose
  /// The servos' position P gains (coxa, femur, tibia) in Protocol 2.0 units (control table 84),
  /// as this build's software wrote them: by default the hardware node's since 2018-06.
  std::array<double, 3> servo_p_gains{double(kCoxaGains.p), double(kFemurTibiaGains.p),
                                      double(kFemurTibiaGains.p)};
  RobotSensors sensors;
  /// A digest of the revision file and its URDF as read (contentDigest): a run records it, so
  /// that resuming it on a robot whose files have changed since is refused. Empty: not from files.
  std::string digest;
  bool operator==(const RobotRevision&) const = default;

  /// The URDF to load: `urdf`, or the bundled one.
  std::filesystem::path urdfPath() const;
  /// The shortest and the "tall" body of this build.
  Morphology tallMorphology() const { return Morphology::fractionOfRange(tall_fraction, limits); }
  /// A gait on a body walked by this build's controller; `ground` replaces the revision's ground
  /// rule where a gait file names its own.
  Candidate candidate(const GaitParams& gait, const Morphology& morphology,
                      const std::optional<GroundHeightRule>& ground = std::nullopt) const;
  /// Why this build cannot sense the terrain ("the robot dyret-2018 has no ..."), empty if it can.
  std::string missingTerrainSensors() const;
  /// @throws ConfigError "<what>: " + missingTerrainSensors() when that is not empty.
  void requireTerrainSensors(const std::string& what) const;
  /// The simulation of this build: its servos, their gains, its controller's rate, its sensors'.
  void applyTo(SimConfig& sim) const {
    sim.imu_rate_hz = sensors.imu_rate_hz;
    sim.imu_noise_sigma = sensors.imu_noise_sigma;
    sim.mocap_rate_hz = sensors.mocap_rate_hz;
    sim.servos = servos;
    sim.control_rate_hz = control_rate_hz;
    sim.servo_p_gain_coxa = servo_p_gains[0];
    sim.servo_p_gain_femur = servo_p_gains[1];
    sim.servo_p_gain_tibia = servo_p_gains[2];
  }
};

}  // namespace dyret
