#include "engine/sim/rigid_bodies.h"

#include <algorithm>

namespace dyret {

namespace {

/// Extension (m, along the joint axis) a baked prismatic joint is built with.
double bakedExtensionM(const RobotModel& model, const Morphology& morphology, int joint) {
  for (const auto& leg : model.legs()) {
    if (joint == leg.femur_extension_joint) {
      return leg.femur_extension_sign * morphology.leg(leg.leg).femur_mm / 1000.0;
    }
    if (joint == leg.tibia_extension_joint) {
      return leg.tibia_extension_sign * morphology.leg(leg.leg).tibia_mm / 1000.0;
    }
  }
  return 0.0;
}

}  // namespace

std::vector<RigidBody> splitIntoBodies(const RobotModel& model, const Morphology& morphology,
                                       bool extensions_as_joints, std::vector<int>& body_of_link) {
  std::vector<RigidBody> bodies(1);
  body_of_link.assign(model.links().size(), -1);
  std::vector<Eigen::Isometry3d> pose_in_body(model.links().size(), Eigen::Isometry3d::Identity());
  // Links are in depth-first order: a parent always comes first.
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    const Link& link = model.links()[i];
    if (link.parent_joint < 0) {
      body_of_link[i] = 0;
      bodies[0].members.emplace_back(static_cast<int>(i), Eigen::Isometry3d::Identity());
      continue;
    }
    const Joint& joint = model.joints()[link.parent_joint];
    const int parent_body = body_of_link[joint.parent_link];
    const Eigen::Isometry3d joint_frame = pose_in_body[joint.parent_link] * joint.origin;
    const bool revolute =
        joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kContinuous;
    const bool moving_prismatic = joint.type == Joint::Type::kPrismatic && extensions_as_joints;
    if (revolute || moving_prismatic) {
      RigidBody body;
      body.parent_body = parent_body;
      body.joint = link.parent_joint;
      body.prismatic = moving_prismatic;
      body.joint_frame_in_parent = joint_frame;
      body.members.emplace_back(static_cast<int>(i), Eigen::Isometry3d::Identity());
      body_of_link[i] = static_cast<int>(bodies.size());
      pose_in_body[i] = Eigen::Isometry3d::Identity();
      bodies.push_back(body);
    } else {
      Eigen::Isometry3d pose = joint_frame;
      if (joint.type == Joint::Type::kPrismatic) {
        pose = pose * Eigen::Translation3d(joint.axis *
                                           bakedExtensionM(model, morphology, link.parent_joint));
      }
      body_of_link[i] = parent_body;
      pose_in_body[i] = pose;
      bodies[parent_body].members.emplace_back(static_cast<int>(i), pose);
    }
  }

  // Mass properties of each body from its members.
  for (RigidBody& body : bodies) {
    double mass = 0.0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const auto& [link, pose] : body.members) {
      const Link& l = model.links()[link];
      mass += l.mass_kg;
      weighted += l.mass_kg * (pose * l.com_m);
    }
    body.mass_kg = std::max(mass, 1e-6);
    body.com_m = mass > 0.0 ? Eigen::Vector3d(weighted / mass) : Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const auto& [link, pose] : body.members) {
      const Link& l = model.links()[link];
      const Eigen::Matrix3d r = pose.linear();
      const Eigen::Vector3d d = pose * l.com_m - body.com_m;
      inertia += r * l.inertia_kg_m2 * r.transpose() +
                 l.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    // Bullet takes a diagonal inertia in the body frame (MuJoCo is given the same). DyRET's
    // parts are stacked along the leg except the extension motors, 42-48 mm inboard: the
    // femur's and tibia's products of inertia are dropped (the tibia's, the larger, is 27 % of
    // its largest moment).
    body.principal_inertia = inertia.diagonal().cwiseMax(1e-9);
  }
  return bodies;
}

void addRotorInertiaToBodies(std::vector<RigidBody>& bodies, const RobotModel& model,
                             const LegServos& servos) {
  for (const auto& leg : model.legs()) {
    const int joints[3] = {leg.coxa_joint, leg.femur_joint, leg.tibia_joint};
    for (int j = 0; j < 3; ++j) {
      const auto body = std::find_if(bodies.begin(), bodies.end(),
                                     [&](const RigidBody& b) { return b.joint == joints[j]; });
      if (body == bodies.end()) {
        continue;
      }
      // The principal inertia is about the body's own axes: the diagonal of J a a^T, exact for
      // the robot's axis-aligned joints.
      const Eigen::Vector3d axis = model.joints()[std::size_t(joints[j])].axis.normalized();
      body->principal_inertia += servos[std::size_t(j)]->rotor_inertia_kg_m2 * axis.cwiseAbs2();
    }
  }
}

}  // namespace dyret
