#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"
#include "engine/sim/course_ground.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/sim/sim_config.h"
#include "engine/sim/surface.h"

namespace dyret {

/// One servo after a physics step, in the controller's sign convention.
struct JointReading {
  double position_rad{0.0};
  double velocity_rad_per_s{0.0};
  double torque_nm{0.0};      ///< what the servo applied during the step
  double max_torque_nm{0.0};  ///< its limit for that step: its motor at the loop's duty and speed
  double duty{0.0};           ///< the position loop's PWM duty cycle for that step (-1..1)
  double trajectory_rad{0.0};  ///< the goal the loop followed: the profile's setpoint
};

/// One servo's own settings as its control table holds them (the emulator's servos, which the
/// host configures one by one); by default every servo runs on SimConfig's gains.
struct ServoSettings {
  bool torque_on{true};
  double p_gain{850.0};  ///< Position P/I/D Gain (84/82/80), control-table units
  double i_gain{0.0};
  double d_gain{0.0};
  /// Profile Velocity (112) in rad/s: the setpoint moves to the goal no faster; 0: a step.
  double profile_velocity_rad_per_s{0.0};
};

struct FootReading {
  bool in_contact{false};
  Eigen::Vector3d force_n{Eigen::Vector3d::Zero()};  ///< ground force on the foot (world)
};

/// The robot after a physics step.
struct PhysicsState {
  double time_s{0.0};
  Eigen::Isometry3d base_pose{Eigen::Isometry3d::Identity()};  ///< body plate frame in world
  Eigen::Vector3d base_com_m{Eigen::Vector3d::Zero()};
  Eigen::Vector3d base_velocity_m_per_s{Eigen::Vector3d::Zero()};  ///< of the base COM, world
  Eigen::Vector3d base_angular_velocity_rad_per_s{Eigen::Vector3d::Zero()};  ///< world
  std::array<std::array<JointReading, 3>, 4> joints{};  ///< [leg][coxa, femur, tibia]
  std::array<FootReading, 4> feet{};
  std::array<LegExtension, 4> extensions{};  ///< current femur/tibia extension (mm)
  bool body_on_ground{false};
  int contact_points{0};
  /// Iterations the constraint solver used in the last step (at most SimConfig's, fewer when it
  /// stopped early on its residual threshold).
  int solver_iterations{0};
};

/// A Bullet Featherstone world with one robot built from a RobotModel and a Morphology and a
/// ground of a Surface. Fixed time step, fixed solver settings: the same inputs give the same
/// trajectory bit for bit. Each revolute joint is a position servo whose torque is limited at
/// every step by its servo's torque-speed line at the supply voltage.
class PhysicsWorld {
 public:
  /// @param base_pose where the body plate frame starts (world, m)
  /// @param initial_angles joint angles to start from (controller convention)
  PhysicsWorld(const RobotModel& model, const Morphology& morphology, const Surface& surface,
               std::uint64_t terrain_seed, const SimConfig& config,
               const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  /// The same robot on the ground of a course: its patches, their surfaces, its bumps.
  PhysicsWorld(const RobotModel& model, const Morphology& morphology,
               std::shared_ptr<const CourseGround> ground, const SimConfig& config,
               const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Position targets for the 12 servos (controller convention), held until changed.
  void setJointTargets(const std::array<LegAngles, 4>& targets);
  /// Leg lengths to move to at the actuators' speed (only with SimConfig::extensions_as_joints).
  void setExtensionTargets(const Morphology& morphology);
  void setVoltage(double voltage_v);
  /// Turns every servo off (limp) or on again.
  void setTorqueEnabled(bool enabled);
  /// One servo's torque, gains and profile (a servo drives only when both it and
  /// setTorqueEnabled are on).
  void setServoSettings(int leg, int joint, const ServoSettings& settings);
  /// Holds the body where it is (a stand, or the operator's hands) or lets it go.
  void setBaseHeld(bool held);
  /// An external force on the body (world frame, N), applied every step until changed: a shove
  /// (the emulator's scripted falls).
  void setBasePush(const Eigen::Vector3d& force_n);

  /// Advances one fixed time step.
  void step();
  const PhysicsState& state() const;
  /// Centres of the four foot spheres (world, m), from the colliders Bullet updated this step.
  std::array<Eigen::Vector3d, 4> footPositions() const;
  /// Shapes of the robot and the ground, in world coordinates.
  SceneSnapshot snapshot() const;
  /// Height of the ground surface under (x, y) (m).
  double groundHeightAt(double x_m, double y_m) const;
  /// The lowest and the highest ground (m): (0, 0) on flat ground.
  std::pair<double, double> groundHeightRange() const;
  const SimConfig& config() const;

 private:
  PhysicsWorld(const RobotModel& model, const Morphology& morphology, const Surface& surface,
               std::uint64_t terrain_seed, std::shared_ptr<const CourseGround> course_ground,
               const SimConfig& config, const Eigen::Isometry3d& base_pose,
               const std::array<LegAngles, 4>& initial_angles);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Height of the body plate frame above flat ground for the robot to stand with its feet at the
/// given angles on the ground, plus a clearance (m).
double standingBaseHeightM(const RobotModel& model, const Morphology& morphology,
                           const std::array<LegAngles, 4>& angles, double clearance_m = 0.002);

}  // namespace dyret
