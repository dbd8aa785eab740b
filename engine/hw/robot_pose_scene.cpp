#include "engine/hw/robot_pose_scene.h"

#include <algorithm>

#include "engine/core/error.h"
#include "engine/kinematics/robot_pose.h"
#include "engine/sim/physics_world.h"  // standingBaseHeightM (kinematics only)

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
    // The IMU's roll and pitch; its yaw drifts and the pose stream has no heading: face +y.
    Attitude a = reading.imu.back().attitude;
    a.yaw_rad = 0.0;
    base.linear() = rotationOf(a);
  }
  base.translation().z() = standingBaseHeightM(model, morphology, reading.joint_angles, 0.002);
  if (reading.position_m) {
    base.translation().x() = reading.position_m->x();
    base.translation().y() = reading.position_m->y();
  }
  // Forward kinematics, not a physics world: this runs ten times a second while the robot walks.
  const std::vector<Eigen::Isometry3d> poses =
      linkPoses(model, morphology, reading.joint_angles, base);
  SceneSnapshot scene;
  scene.time_s = reading.time_s;
  scene.base_pose = base;
  for (std::size_t link = 0; link < model.links().size(); ++link) {
    for (const Shape& shape : model.links()[link].visuals) {
      scene.shapes.push_back(
          SceneShape{shape.type, shape.size, poses[link] * shape.origin, shape.rgba, int(link)});
    }
  }
  return scene;
}

}  // namespace dyret::hw
