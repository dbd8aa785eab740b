#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "engine/sim/physics_world.h"

namespace dyret {

/// The Bullet Featherstone world: the robot one multibody, each servo a joint motor whose
/// impulse is limited at every step by its DC motor's torque at the loop's duty and the joint's
/// speed, the ground static bodies (one per patch of one surface).
class BulletWorld : public PhysicsWorld {
 public:
  /// @param base_pose where the body plate frame starts (world, m)
  /// @param initial_angles joint angles to start from (controller convention)
  BulletWorld(const RobotModel& model, const Morphology& morphology, const Surface& surface,
              std::uint64_t terrain_seed, const SimConfig& config,
              const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  /// The same robot on the ground of a course: its patches, their surfaces, its bumps.
  BulletWorld(const RobotModel& model, const Morphology& morphology,
              std::shared_ptr<const CourseGround> ground, const SimConfig& config,
              const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  ~BulletWorld() override;

  void setJointTargets(const std::array<LegAngles, 4>& targets) override;
  void setExtensionTargets(const Morphology& morphology) override;
  void setVoltage(double voltage_v) override;
  void setTorqueEnabled(bool enabled) override;
  void setServoSettings(int leg, int joint, const ServoSettings& settings) override;
  void setBaseHeld(bool held) override;
  void setBasePush(const Eigen::Vector3d& force_n) override;
  void step() override;
  const PhysicsState& state() const override;
  /// From the colliders Bullet updated this step.
  std::array<Eigen::Vector3d, 4> footPositions() const override;
  SceneSnapshot snapshot() const override;
  const SimConfig& config() const override;
  const WorldGround& ground() const override;

 private:
  BulletWorld(const RobotModel& model, const Morphology& morphology, WorldGround ground,
              const SimConfig& config, const Eigen::Isometry3d& base_pose,
              const std::array<LegAngles, 4>& initial_angles);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyret
