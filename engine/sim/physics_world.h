#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <utility>

#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"
#include "engine/sim/course_ground.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/sim/servo_loop.h"
#include "engine/sim/sim_config.h"
#include "engine/sim/surface.h"
#include "engine/sim/world_ground.h"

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

/// A physics world with one robot built from a RobotModel and a Morphology on a ground: the
/// engine-neutral face of the Bullet world (BulletWorld) and the MuJoCo one (engine/mujoco).
/// Fixed time step, fixed solver settings: the same inputs give the same trajectory bit for bit.
/// Each revolute joint is a Dynamixel position servo (ServoModel) at the supply voltage.
class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;
  PhysicsWorld() = default;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Position targets for the 12 servos (controller convention), held until changed.
  virtual void setJointTargets(const std::array<LegAngles, 4>& targets) = 0;
  /// Leg lengths to move to at the actuators' speed (only with SimConfig::extensions_as_joints).
  virtual void setExtensionTargets(const Morphology& morphology) = 0;
  virtual void setVoltage(double voltage_v) = 0;
  /// Turns every servo off (limp) or on again.
  virtual void setTorqueEnabled(bool enabled) = 0;
  /// One servo's torque, gains and profile (a servo drives only when both it and
  /// setTorqueEnabled are on).
  virtual void setServoSettings(int leg, int joint, const ServoSettings& settings) = 0;
  /// Holds the body where it is (a stand, or the operator's hands) or lets it go.
  virtual void setBaseHeld(bool held) = 0;
  /// An external force on the body (world frame, N), applied every step until changed: a shove
  /// (the emulator's scripted falls).
  virtual void setBasePush(const Eigen::Vector3d& force_n) = 0;

  /// Advances one fixed time step.
  virtual void step() = 0;
  virtual const PhysicsState& state() const = 0;
  /// Centres of the four foot spheres (world, m) after the last step.
  virtual std::array<Eigen::Vector3d, 4> footPositions() const = 0;
  /// Shapes of the robot and the ground, in world coordinates.
  virtual SceneSnapshot snapshot() const = 0;
  virtual const SimConfig& config() const = 0;
  /// What the world stands on.
  virtual const WorldGround& ground() const = 0;

  /// Height of the ground surface under (x, y) (m).
  double groundHeightAt(double x_m, double y_m) const { return ground().heightAt(x_m, y_m); }
  /// The lowest and the highest ground (m): (0, 0) on flat ground.
  std::pair<double, double> groundHeightRange() const { return ground().heightRange(); }
};

/// Height of the body plate frame above flat ground for the robot to stand with its feet at the
/// given angles on the ground, plus a clearance (m).
double standingBaseHeightM(const RobotModel& model, const Morphology& morphology,
                           const std::array<LegAngles, 4>& angles, double clearance_m = 0.002);

}  // namespace dyret
