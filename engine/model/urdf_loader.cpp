#include "engine/model/urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"

namespace dyret {

namespace {

/// Collects urdfdom's console_bridge messages while it parses (it reports errors only there).
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      messages.push_back(text);
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors.push_back(text);
    }
  }
  std::vector<std::string> messages;
  std::vector<std::string> errors;  ///< urdfdom goes on past some (a bad mass drops it)
};

std::mutex& consoleBridgeMutex() {
  static std::mutex mutex;
  return mutex;
}

/// Runs urdfdom with its console output redirected into `messages`.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml,
                                               std::vector<std::string>& messages,
                                               std::vector<std::string>& errors) {
  std::lock_guard lock(consoleBridgeMutex());
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {  // urdfdom does not throw today; stay safe if it ever does
    handler.messages.emplace_back(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  messages = std::move(handler.messages);
  errors = std::move(handler.errors);
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  iso.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return iso;
}

std::optional<Shape> toShape(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                             const std::string& link_name, std::vector<std::string>* warnings) {
  if (!geometry) {
    return std::nullopt;
  }
  Shape shape;
  shape.origin = toIsometry(origin);
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.type = Shape::Type::kBox;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      return shape;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      shape.type = Shape::Type::kCylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      return shape;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      shape.type = Shape::Type::kSphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      return shape;
    }
    default:
      if (warnings != nullptr) {
        warnings->push_back("link '" + link_name + "': mesh shapes are not supported; ignored");
      }
      return std::nullopt;
  }
}

Joint::Type toJointType(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::REVOLUTE:
      return Joint::Type::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return Joint::Type::kContinuous;
    case urdf::Joint::PRISMATIC:
      return Joint::Type::kPrismatic;
    case urdf::Joint::FIXED:
      return Joint::Type::kFixed;
    default:
      return Joint::Type::kOther;
  }
}

/// Our own link/joint tables, in depth-first order from the root (children by name).
struct Tables {
  std::vector<Link> links;
  std::vector<Joint> joints;
};

/// Refuses physically impossible values that the URDF parser accepts (a nan or negative mass, a
/// joint whose lower limit is above its upper one), naming the link or joint.
void checkPlausible(const urdf::ModelInterface& model, const std::string& source) {
  for (const auto& [name, link] : model.links_) {
    if (!link->inertial) {
      continue;
    }
    const auto& in = *link->inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0) {
      throw ModelError(source + ": link '" + excerpt(name) + "': mass " + formatNumber(in.mass) +
                       " kg must be a finite number >= 0");
    }
    for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}) {
      if (!std::isfinite(v)) {
        throw ModelError(source + ": link '" + excerpt(name) + "': inertia must be finite");
      }
    }
  }
  for (const auto& [name, joint] : model.joints_) {
    if (!joint->limits) {
      continue;
    }
    const auto& l = *joint->limits;
    const bool limited = joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC;
    if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || (limited && l.lower > l.upper)) {
      throw ModelError(source + ": joint '" + excerpt(name) + "': limits lower " +
                       formatNumber(l.lower) + " and upper " + formatNumber(l.upper) +
                       " must be finite with lower <= upper");
    }
    if (!std::isfinite(l.effort) || l.effort < 0.0 || !std::isfinite(l.velocity) ||
        l.velocity < 0.0) {
      throw ModelError(source + ": joint '" + excerpt(name) +
                       "': effort and velocity limits must be finite and >= 0");
    }
  }
}

Tables buildTables(const urdf::ModelInterface& model, std::vector<std::string>* warnings) {
  Tables tables;
  std::map<std::string, urdf::MaterialSharedPtr> materials(model.materials_.begin(),
                                                           model.materials_.end());

  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent_joint) {
        Link link;
        link.name = ulink->name;
        link.parent_joint = parent_joint;
        if (ulink->inertial) {
          const auto& in = *ulink->inertial;
          const Eigen::Isometry3d frame = toIsometry(in.origin);
          Eigen::Matrix3d inertia;
          inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
          link.mass_kg = in.mass;
          link.com_m = frame.translation();
          link.inertia_kg_m2 = frame.linear() * inertia * frame.linear().transpose();
        }
        for (const auto& visual : ulink->visual_array) {
          if (auto shape = toShape(visual->geometry, visual->origin, link.name, warnings)) {
            urdf::MaterialSharedPtr material = visual->material;
            if (!material && materials.count(visual->material_name) != 0) {
              material = materials[visual->material_name];
            }
            if (material) {
              shape->rgba = Eigen::Vector4f(material->color.r, material->color.g, material->color.b,
                                            material->color.a);
            }
            link.visuals.push_back(*shape);
          }
        }
        for (const auto& collision : ulink->collision_array) {
          if (auto shape = toShape(collision->geometry, collision->origin, link.name, warnings)) {
            link.collisions.push_back(*shape);
          }
        }
        const int link_index = static_cast<int>(tables.links.size());
        tables.links.push_back(std::move(link));

        std::vector<urdf::JointSharedPtr> children = ulink->child_joints;
        std::sort(children.begin(), children.end(),
                  [](const auto& a, const auto& b) { return a->name < b->name; });
        for (const auto& ujoint : children) {
          Joint joint;
          joint.name = ujoint->name;
          joint.type = toJointType(ujoint->type);
          joint.parent_link = link_index;
          joint.origin = toIsometry(ujoint->parent_to_joint_origin_transform);
          joint.axis = Eigen::Vector3d(ujoint->axis.x, ujoint->axis.y, ujoint->axis.z);
          if (joint.axis.norm() > 0.0) {
            joint.axis.normalize();
          }
          if (ujoint->limits) {
            joint.lower = ujoint->limits->lower;
            joint.upper = ujoint->limits->upper;
            joint.effort = ujoint->limits->effort;
            joint.velocity = ujoint->limits->velocity;
          }
          if (ujoint->dynamics) {
            joint.damping = ujoint->dynamics->damping;
            joint.friction = ujoint->dynamics->friction;
          }
          const int joint_index = static_cast<int>(tables.joints.size());
          tables.joints.push_back(joint);
          tables.links[link_index].child_joints.push_back(joint_index);
          auto child = model.getLink(ujoint->child_link_name);
          visit(child, joint_index);
        }
      };
  visit(model.getRoot(), -1);

  // Child link indices: each link knows its parent joint.
  for (std::size_t i = 0; i < tables.links.size(); ++i) {
    if (tables.links[i].parent_joint >= 0) {
      tables.joints[tables.links[i].parent_joint].child_link = static_cast<int>(i);
    }
  }
  return tables;
}

/// Poses of every link frame in the root frame with all joints at zero.
std::vector<Eigen::Isometry3d> zeroPoseLinkFrames(const Tables& tables) {
  std::vector<Eigen::Isometry3d> frames(tables.links.size(), Eigen::Isometry3d::Identity());
  // Depth-first order guarantees a parent comes before its children.
  for (std::size_t i = 0; i < tables.links.size(); ++i) {
    const int parent_joint = tables.links[i].parent_joint;
    if (parent_joint >= 0) {
      const Joint& joint = tables.joints[parent_joint];
      frames[i] = frames[joint.parent_link] * joint.origin;
    }
  }
  return frames;
}

bool isAncestorJoint(const Tables& tables, int ancestor, int joint) {
  for (int link = tables.joints[joint].parent_link; link >= 0;) {
    const int parent = tables.links[link].parent_joint;
    if (parent == ancestor) {
      return true;
    }
    if (parent < 0) {
      return false;
    }
    link = tables.joints[parent].parent_link;
  }
  return false;
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.norm() > 0.0 && std::abs(std::abs(a.normalized().dot(b.normalized())) - 1.0) < 1e-6;
}

class LegFinder {
 public:
  LegFinder(const Tables& tables, const std::string& source) : tables_(tables), source_(source) {
    frames_ = zeroPoseLinkFrames(tables);
  }

  LegDescription find(Leg leg) {
    const std::string prefix(legPrefix(leg));
    LegDescription d;
    d.leg = leg;
    d.coxa_joint = requireRevolute(prefix + "_joint0", leg);
    d.femur_joint = requireRevolute(prefix + "_joint1", leg);
    d.tibia_joint = requireRevolute(prefix + "_joint2", leg);
    d.femur_extension_joint = optionalPrismatic(prefix + "_ext0", leg);
    d.tibia_extension_joint = optionalPrismatic(prefix + "_ext1", leg);

    // The chain must run coxa -> femur (-> femur extension) -> tibia (-> tibia extension).
    std::vector<int> chain = {d.coxa_joint, d.femur_joint};
    if (d.femur_extension_joint >= 0) {
      chain.push_back(d.femur_extension_joint);
    }
    chain.push_back(d.tibia_joint);
    if (d.tibia_extension_joint >= 0) {
      chain.push_back(d.tibia_extension_joint);
    }
    for (std::size_t i = 1; i < chain.size(); ++i) {
      if (!isAncestorJoint(tables_, chain[i - 1], chain[i])) {
        fail(leg, "joint '" + tables_.joints[chain[i]].name + "' is not below '" +
                      tables_.joints[chain[i - 1]].name + "' in the kinematic tree");
      }
    }

    // Axes as the closed-form kinematics need them (sign is free, direction is not).
    if (!parallel(jointAxisInRoot(d.coxa_joint), Eigen::Vector3d::UnitY())) {
      fail(leg, "the coxa joint axis must be parallel to the body's forward (y) axis");
    }
    for (int joint : {d.femur_joint, d.tibia_joint}) {
      if (!parallel(jointAxisInRoot(joint), Eigen::Vector3d::UnitX())) {
        fail(leg, "joint '" + tables_.joints[joint].name +
                      "' must pitch about the body's lateral (x) axis");
      }
    }
    for (int joint : {d.femur_extension_joint, d.tibia_extension_joint}) {
      if (joint >= 0 && !parallel(jointAxisInRoot(joint), Eigen::Vector3d::UnitZ())) {
        fail(leg, "extension joint '" + tables_.joints[joint].name +
                      "' must slide along the leg (z axis at zero pose)");
      }
    }

    findFoot(d);
    const Eigen::Vector3d hip = jointPosition(d.coxa_joint);
    const Eigen::Vector3d femur_axis = jointPosition(d.femur_joint);
    const Eigen::Vector3d knee = jointPosition(d.tibia_joint);
    const Eigen::Vector3d foot_centre = frames_[d.foot_link].translation();
    d.hip_position_m = hip;
    d.lengths.coxa_offset_mm = 1000.0 * (femur_axis - hip).norm();
    d.lengths.femur_mm = 1000.0 * (knee - femur_axis).norm();
    d.lengths.tibia_mm = 1000.0 * ((foot_centre - knee).norm() + d.foot_radius_m);
    if (d.lengths.femur_mm <= 0.0 || d.lengths.tibia_mm <= 0.0) {
      fail(leg, "femur and tibia must have a positive length");
    }
    d.coxa_axis_sign = axisSign(d.coxa_joint, Eigen::Vector3d::UnitY());
    d.femur_axis_sign = axisSign(d.femur_joint, -Eigen::Vector3d::UnitX());
    d.tibia_axis_sign = axisSign(d.tibia_joint, -Eigen::Vector3d::UnitX());
    if (d.femur_extension_joint >= 0) {
      d.femur_extension_sign = axisSign(d.femur_extension_joint, -Eigen::Vector3d::UnitZ());
    }
    if (d.tibia_extension_joint >= 0) {
      d.tibia_extension_sign = axisSign(d.tibia_extension_joint, -Eigen::Vector3d::UnitZ());
    }
    d.femur_extension = extensionRange(d.femur_extension_joint, leg);
    d.tibia_extension = extensionRange(d.tibia_extension_joint, leg);
    return d;
  }

 private:
  [[noreturn]] void fail(Leg leg, const std::string& reason) const {
    throw ModelError(source_ + ": leg " + std::string(legCode(leg)) + ": " + reason);
  }

  int findJoint(const std::string& name) const {
    for (std::size_t i = 0; i < tables_.joints.size(); ++i) {
      if (tables_.joints[i].name == name) {
        return static_cast<int>(i);
      }
    }
    return -1;
  }

  int requireRevolute(const std::string& name, Leg leg) const {
    const int index = findJoint(name);
    if (index < 0) {
      throw ModelError(source_ + ": not a DyRET-style quadruped: no joint '" + name +
                       "' (each leg needs revolute {leg}_joint0/1/2)");
    }
    const auto type = tables_.joints[index].type;
    if (type != Joint::Type::kRevolute && type != Joint::Type::kContinuous) {
      fail(leg, "joint '" + name + "' must be revolute");
    }
    return index;
  }

  int optionalPrismatic(const std::string& name, Leg leg) const {
    const int index = findJoint(name);
    if (index >= 0 && tables_.joints[index].type != Joint::Type::kPrismatic) {
      fail(leg, "joint '" + name + "' must be prismatic");
    }
    return index;
  }

  Eigen::Vector3d jointAxisInRoot(int joint) const {
    const Joint& j = tables_.joints[joint];
    return frames_[j.parent_link].linear() * j.origin.linear() * j.axis;
  }

  double axisSign(int joint, const Eigen::Vector3d& convention) const {
    return jointAxisInRoot(joint).dot(convention) >= 0.0 ? 1.0 : -1.0;
  }

  Eigen::Vector3d jointPosition(int joint) const {
    const Joint& j = tables_.joints[joint];
    return (frames_[j.parent_link] * j.origin).translation();
  }

  /// The foot: the link with a sphere collision shape in the subtree of the leg's last joint.
  void findFoot(LegDescription& d) const {
    const int last_joint = d.tibia_extension_joint >= 0 ? d.tibia_extension_joint : d.tibia_joint;
    std::vector<int> stack = {tables_.joints[last_joint].child_link};
    while (!stack.empty()) {
      const int link = stack.back();
      stack.pop_back();
      for (const Shape& shape : tables_.links[link].collisions) {
        if (shape.type == Shape::Type::kSphere) {
          d.foot_link = link;
          d.foot_radius_m = shape.size.x();
          return;
        }
      }
      for (int child : tables_.links[link].child_joints) {
        stack.push_back(tables_.joints[child].child_link);
      }
    }
    fail(d.leg, "no foot: no link below '" + tables_.joints[last_joint].name +
                    "' has a sphere collision shape");
  }

  /// Extension in mm along the leg (longer = positive) from the joint's limits.
  ExtensionRange extensionRange(int joint, Leg leg) const {
    if (joint < 0) {
      return {};
    }
    const Joint& j = tables_.joints[joint];
    // Positive extension lengthens the leg: the axis points down the leg (-z at zero pose).
    const double sign = jointAxisInRoot(joint).z() < 0.0 ? 1.0 : -1.0;
    ExtensionRange range{1000.0 * std::min(sign * j.lower, sign * j.upper),
                         1000.0 * std::max(sign * j.lower, sign * j.upper)};
    if (range.min_mm < -1e-9) {
      fail(leg, "extension joint '" + j.name + "' would shorten the leg below its base length");
    }
    return range;
  }

  const Tables& tables_;
  const std::string& source_;
  std::vector<Eigen::Isometry3d> frames_;
};

std::string joinMessages(const std::vector<std::string>& messages) {
  if (messages.empty()) {
    return "not a valid URDF";
  }
  std::string joined;
  for (const auto& message : messages) {
    if (!joined.empty()) {
      joined += "; ";
    }
    joined += message;
  }
  // One line: urdfdom's messages may carry newlines.
  std::replace(joined.begin(), joined.end(), '\n', ' ');
  return joined;
}

}  // namespace

RobotModel parseRobotModel(const std::string& urdf_xml, const std::string& source_name,
                           std::vector<std::string>* warnings) {
  if (urdf_xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ModelError(source_name + ": the file is empty");
  }
  if (urdf_xml.find('\0') != std::string::npos) {
    throw ModelError(source_name + ": not a text file (contains NUL bytes)");
  }
  std::vector<std::string> messages;
  std::vector<std::string> errors;
  const auto model = parseWithUrdfdom(urdf_xml, messages, errors);
  if (!errors.empty()) {
    throw ModelError(source_name + ": invalid URDF: " + joinMessages(errors));
  }
  if (!model || !model->getRoot()) {
    throw ModelError(source_name + ": invalid URDF: " + joinMessages(messages));
  }
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), messages.begin(), messages.end());
  }

  checkPlausible(*model, source_name);
  Tables tables = buildTables(*model, warnings);
  LegFinder finder(tables, source_name);
  std::array<LegDescription, 4> legs;
  for (Leg leg : kAllLegs) {
    legs[legIndex(leg)] = finder.find(leg);
  }
  return RobotModel(model->getName(), std::move(tables.links), std::move(tables.joints), 0,
                    std::move(legs));
}

RobotModel loadRobotModel(const std::filesystem::path& urdf_path,
                          std::vector<std::string>* warnings) {
  const auto text = readWholeFile(urdf_path);
  if (!text) {
    throw ModelError(urdf_path.string() + ": no such file or not readable");
  }
  return parseRobotModel(*text, urdf_path.string(), warnings);
}

}  // namespace dyret
