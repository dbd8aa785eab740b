#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "engine/sim/physics_world.h"

namespace dyret {

/// The MuJoCo world: the same rigid bodies, ground and servo model as BulletWorld's, compiled
/// from an MJCF written in memory. Each servo's DC motor, tau = k_t (d V - k_e w) / R, is split
/// into its drive k_t d V / R (a motor actuator) and its back-EMF damping k_t k_e / R (the joint's
/// damping, integrated implicitly, so the stiff servos stay stable at 250 Hz).
class MujocoWorld : public PhysicsWorld {
 public:
  /// @throws Error when MuJoCo refuses the model (a message naming what it refused)
  MujocoWorld(const RobotModel& model, const Morphology& morphology, const Surface& surface,
              std::uint64_t terrain_seed, const SimConfig& config,
              const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  MujocoWorld(const RobotModel& model, const Morphology& morphology,
              std::shared_ptr<const CourseGround> ground, const SimConfig& config,
              const Eigen::Isometry3d& base_pose, const std::array<LegAngles, 4>& initial_angles);
  ~MujocoWorld() override;

  void setJointTargets(const std::array<LegAngles, 4>& targets) override;
  void setExtensionTargets(const Morphology& morphology) override;
  void setVoltage(double voltage_v) override;
  void setTorqueEnabled(bool enabled) override;
  void setServoSettings(int leg, int joint, const ServoSettings& settings) override;
  void setBaseHeld(bool held) override;
  void setBasePush(const Eigen::Vector3d& force_n) override;
  void step() override;
  const PhysicsState& state() const override;
  std::array<Eigen::Vector3d, 4> footPositions() const override;
  SceneSnapshot snapshot() const override;
  const SimConfig& config() const override;
  const WorldGround& ground() const override;

  /// The MJCF the world was compiled from (for inspection and tests).
  const std::string& mjcf() const;

 private:
  MujocoWorld(const RobotModel& model, const Morphology& morphology, WorldGround ground,
              const SimConfig& config, const Eigen::Isometry3d& base_pose,
              const std::array<LegAngles, 4>& initial_angles);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyret
