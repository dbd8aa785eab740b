// engine/model: the immutable robot description (links, joints, limits, inertias, shapes) read
// from URDF, the discovery of the four legs in it, and the bounded leg-length morphology.
// Depends on core/ and Eigen; urdfdom is used only inside urdf_loader.cpp.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/leg.h"

namespace dyret {

/// A primitive shape attached to a link, in the link frame (SI units).
struct Shape {
  enum class Type { kBox, kCylinder, kSphere };
  Type type{Type::kBox};
  /// Box: full extents x, y, z. Cylinder (along z): radius, length, unused. Sphere: radius.
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  Eigen::Vector4f rgba{0.6F, 0.6F, 0.6F, 1.0F};
};

struct Link {
  std::string name;
  double mass_kg{0.0};
  /// Centre of mass and inertia about it, in the link frame.
  Eigen::Vector3d com_m{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d inertia_kg_m2{Eigen::Matrix3d::Zero()};
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  int parent_joint{-1};           ///< index into RobotModel::joints(), -1 for the root
  std::vector<int> child_joints;  ///< indices into RobotModel::joints()
};

struct Joint {
  enum class Type { kFixed, kRevolute, kContinuous, kPrismatic, kOther };
  std::string name;
  Type type{Type::kFixed};
  int parent_link{-1};
  int child_link{-1};
  /// Pose of the joint frame (= child link frame at zero position) in the parent link frame.
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitX()};
  double lower{0.0};     ///< rad or m
  double upper{0.0};     ///< rad or m
  double effort{0.0};    ///< N m or N
  double velocity{0.0};  ///< rad/s or m/s
  double damping{0.0};
  double friction{0.0};
};

/// Lengths of one leg's kinematic chain at zero extension (mm), read off the URDF.
struct LegLengths {
  double coxa_offset_mm{0.0};  ///< coxa roll axis to femur pitch axis
  double femur_mm{0.0};        ///< femur pitch axis to knee axis
  double tibia_mm{0.0};        ///< knee axis to the sole of the foot
};

/// Range of a leg-length extension (mm).
struct ExtensionRange {
  double min_mm{0.0};
  double max_mm{0.0};
  bool operator==(const ExtensionRange&) const = default;
};

/// Where one leg's joints are in the model (indices into RobotModel::joints()).
struct LegDescription {
  Leg leg{Leg::kFrontLeft};
  int coxa_joint{-1};
  int femur_joint{-1};
  int tibia_joint{-1};
  int femur_extension_joint{-1};  ///< -1 when the leg has no telescopic femur
  int tibia_extension_joint{-1};  ///< -1 when the leg has no telescopic tibia
  int foot_link{-1};
  double foot_radius_m{0.0};
  /// Coxa axis position in the base link frame.
  Eigen::Vector3d hip_position_m{Eigen::Vector3d::Zero()};
  /// +1 where the URDF joint turns the controller's way (coxa about +y, femur and tibia about
  /// -x, extensions along -z = longer), -1 where it is the other way round: the URDF joint
  /// position is sign * controller value.
  double coxa_axis_sign{1.0};
  double femur_axis_sign{1.0};
  double tibia_axis_sign{1.0};
  double femur_extension_sign{1.0};
  double tibia_extension_sign{1.0};
  LegLengths lengths;
  ExtensionRange femur_extension;
  ExtensionRange tibia_extension;
};

/// An immutable robot description. Build it with loadRobotModel(); share it by const reference.
class RobotModel {
 public:
  RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints, int root_link,
             std::array<LegDescription, 4> legs);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  int rootLink() const { return root_link_; }
  const LegDescription& leg(Leg which) const { return legs_[legIndex(which)]; }
  const std::array<LegDescription, 4>& legs() const { return legs_; }

  double totalMassKg() const;
  std::optional<int> findLink(const std::string& name) const;
  std::optional<int> findJoint(const std::string& name) const;

 private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  int root_link_{0};
  std::array<LegDescription, 4> legs_;
};

}  // namespace dyret
