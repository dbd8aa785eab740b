#include "engine/kinematics/robot_pose.h"

namespace dyret {

namespace {

/// The joint's position in URDF terms (rad or m): the controller's value times its sign.
double jointPosition(const RobotModel& model, const Morphology& morphology,
                     const std::array<LegAngles, 4>& angles, int joint) {
  for (const LegDescription& leg : model.legs()) {
    const LegAngles& a = angles[legIndex(leg.leg)];
    const LegExtension& e = morphology.leg(leg.leg);
    if (joint == leg.coxa_joint) return leg.coxa_axis_sign * a.coxa_rad;
    if (joint == leg.femur_joint) return leg.femur_axis_sign * a.femur_rad;
    if (joint == leg.tibia_joint) return leg.tibia_axis_sign * a.tibia_rad;
    if (joint == leg.femur_extension_joint) return leg.femur_extension_sign * e.femur_mm / 1000.0;
    if (joint == leg.tibia_extension_joint) return leg.tibia_extension_sign * e.tibia_mm / 1000.0;
  }
  return 0.0;
}

}  // namespace

std::vector<Eigen::Isometry3d> linkPoses(const RobotModel& model, const Morphology& morphology,
                                         const std::array<LegAngles, 4>& angles,
                                         const Eigen::Isometry3d& base_pose) {
  std::vector<Eigen::Isometry3d> poses(model.links().size(), base_pose);
  // Links are in depth-first order: a parent always comes first.
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    const Link& link = model.links()[i];
    if (link.parent_joint < 0) {
      continue;
    }
    const Joint& joint = model.joints()[static_cast<std::size_t>(link.parent_joint)];
    const double q = jointPosition(model, morphology, angles, link.parent_joint);
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    switch (joint.type) {
      case Joint::Type::kRevolute:
      case Joint::Type::kContinuous:
        motion.linear() = Eigen::AngleAxisd(q, joint.axis.normalized()).toRotationMatrix();
        break;
      case Joint::Type::kPrismatic:
        motion.translation() = joint.axis * q;
        break;
      case Joint::Type::kFixed:
      case Joint::Type::kOther:
        break;
    }
    poses[i] = poses[static_cast<std::size_t>(joint.parent_link)] * joint.origin * motion;
  }
  return poses;
}

}  // namespace dyret
