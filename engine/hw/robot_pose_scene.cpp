#include "engine/hw/robot_pose_scene.h"

#include <algorithm>

#include "engine/core/error.h"
#include "engine/sim/physics_world.h"

namespace dyret::hw {

SceneSnapshot sceneOfReading(const RobotModel& model, const RobotReading& reading) {
  const MorphologyLimits limits = MorphologyLimits::fromModel(model);
  std::array<LegExtension, 4> legs = reading.leg_length_mm;
  for (LegExtension& e : legs) {
    e.femur_mm = std::clamp(e.femur_mm, limits.femur.min_mm, limits.femur.max_mm);
    e.tibia_mm = std::clamp(e.tibia_mm, limits.tibia.min_mm, limits.tibia.max_mm);
  }
  const Morphology morphology = Morphology::perLeg(legs, limits);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  if (!reading.imu.empty()) {
    // Roll about the forward (y) axis, pitch about the lateral (x) axis.
    const Attitude& a = reading.imu.back().attitude;
    base.linear() = (Eigen::AngleAxisd(a.pitch_rad, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(a.roll_rad, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
  }
  base.translation().z() = standingBaseHeightM(model, morphology, reading.joint_angles, 0.002);
  if (reading.position_m) {
    base.translation().x() = reading.position_m->x();
    base.translation().y() = reading.position_m->y();
  }
  SimConfig config;
  config.extensions_as_joints = false;
  const PhysicsWorld world(model, morphology, Surface{}, 1, config, base, reading.joint_angles);
  return world.snapshot();
}

}  // namespace dyret::hw
