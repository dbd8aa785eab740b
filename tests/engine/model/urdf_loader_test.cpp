#include "engine/model/urdf_loader.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.h"
#include "engine/kinematics/robot_pose.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(UrdfLoader, LoadsTheBundledDyret) {
  std::vector<std::string> warnings;
  const RobotModel model = loadRobotModel(test::bundledUrdf(), &warnings);
  EXPECT_EQ(model.name(), "dyret");
  EXPECT_TRUE(warnings.empty());
  // Body 0.680 kg + four legs of 1.1265 kg (each leg's coxa servo fixed to the body).
  EXPECT_NEAR(model.totalMassKg(), 0.680 + 4 * 1.1265, 1e-9);
  for (Leg leg : kAllLegs) {
    const LegDescription& d = model.leg(leg);
    const std::string prefix(legPrefix(leg));
    EXPECT_EQ(model.joints()[d.coxa_joint].name, prefix + "_joint0");
    EXPECT_EQ(model.joints()[d.femur_joint].name, prefix + "_joint1");
    EXPECT_EQ(model.joints()[d.tibia_joint].name, prefix + "_joint2");
    EXPECT_EQ(model.joints()[d.femur_extension_joint].name, prefix + "_ext0");
    EXPECT_EQ(model.joints()[d.tibia_extension_joint].name, prefix + "_ext1");
    // The controller's link lengths, the tibia to the sole of the foot.
    EXPECT_NEAR(d.lengths.coxa_offset_mm, 72.0, 1e-9);
    EXPECT_NEAR(d.lengths.femur_mm, 185.0, 1e-9);
    EXPECT_NEAR(d.lengths.tibia_mm, 255.0, 1e-9);
    EXPECT_NEAR(d.foot_radius_m, 0.0142, 1e-12);
    EXPECT_NEAR(d.femur_extension.max_mm, 50.0, 1e-9);
    EXPECT_NEAR(d.tibia_extension.max_mm, 95.0, 1e-9);
    EXPECT_EQ(d.coxa_axis_sign, 1.0);
    EXPECT_EQ(d.femur_axis_sign, 1.0);
    EXPECT_EQ(d.tibia_axis_sign, 1.0);
    const Joint& coxa = model.joints()[d.coxa_joint];
    EXPECT_NEAR(coxa.lower, -1.57, 1e-12);
    EXPECT_NEAR(coxa.effort, 6.0, 1e-12);
    EXPECT_NEAR(model.joints()[d.femur_joint].effort, 10.0, 1e-12);
    // Left legs on -x, front legs on +y.
    EXPECT_EQ(d.hip_position_m.x() > 0, isRightLeg(leg));
    EXPECT_EQ(d.hip_position_m.y() > 0, isFrontLeg(leg));
  }
  // Every link has a positive mass and a symmetric, positive-definite inertia.
  for (const Link& link : model.links()) {
    EXPECT_GT(link.mass_kg, 0.0) << link.name;
    EXPECT_TRUE(link.inertia_kg_m2.isApprox(link.inertia_kg_m2.transpose())) << link.name;
    EXPECT_GT(link.inertia_kg_m2.determinant(), 0.0) << link.name;
  }
}

// The robot's Gazebo xacro (tonnesfn/dyret_simulation, dyret_description/urdf) puts the centre
// of mass 199.4 mm below the plate's underside, legs straight and unextended. This file keeps its
// parts and their places, scaled to the controller's longer femur and tibia and hung from hips
// 48.1 mm below the plate's centre (the xacro: below its underside): within a millimetre.
TEST(UrdfLoader, TheBundledDyretsMassesSitWhereTheRobotsGazeboXacroPutsThem) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  const std::vector<Eigen::Isometry3d> poses =
      linkPoses(model, Morphology{}, {}, Eigen::Isometry3d::Identity());
  double mass = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    mass += model.links()[i].mass_kg;
    weighted += model.links()[i].mass_kg * (poses[i] * model.links()[i].com_m);
  }
  const Eigen::Vector3d com = weighted / mass;
  const double plate_underside_m = -0.0135 / 2;
  EXPECT_NEAR((com.z() - plate_underside_m) * 1000, -199.4, 1.0);
  EXPECT_NEAR(com.x() * 1000, 0.0, 3.0);  // the hips are a few mm asymmetric
  for (Leg leg : kAllLegs) {
    const std::string prefix(legPrefix(leg));
    // The coxa servo is fixed to the body: only its horn and brackets turn with the coxa.
    const auto servo = model.findLink(prefix + "_coxa_servo");
    ASSERT_TRUE(servo.has_value()) << prefix;
    EXPECT_EQ(model.joints()[model.links()[*servo].parent_joint].type, Joint::Type::kFixed);
    EXPECT_NEAR(model.links()[*servo].mass_kg, 0.1295, 1e-12);
    EXPECT_NEAR(model.links()[*model.findLink(prefix + "_coxa")].mass_kg, 0.034, 1e-12);
    // The extension motors pull the femur's and the tibia's centres of mass inboard.
    const double inward = isRightLeg(leg) ? -1.0 : 1.0;
    EXPECT_GT(inward * model.links()[*model.findLink(prefix + "_femur")].com_m.x(), 0.015);
    EXPECT_GT(inward * model.links()[*model.findLink(prefix + "_tibia")].com_m.x(), 0.025);
  }
}

/// A small quadruped URDF in the DyRET naming; `drop` removes the lines naming it, `replace`
/// swaps text, to make broken variants.
std::string quadruped(const std::string& coxa_axis = "0 1 0", bool extensions = true) {
  std::string xml =
      "<robot name=\"quad\"><link name=\"base\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial></link>";
  for (const std::string leg : {"fl", "fr", "br", "bl"}) {
    const auto link = [&](const std::string& name, const std::string& extra = "") {
      return "<link name=\"" + leg + "_" + name +
             "\"><inertial><mass value=\"0.1\"/>"
             "<inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
             "</inertial>" +
             extra + "</link>";
    };
    const auto joint = [&](const std::string& name, const std::string& type,
                           const std::string& parent, const std::string& child,
                           const std::string& xyz, const std::string& axis) {
      return "<joint name=\"" + leg + "_" + name + "\" type=\"" + type + "\"><parent link=\"" +
             parent + "\"/><child link=\"" + leg + "_" + child + "\"/><origin xyz=\"" + xyz +
             "\"/><axis xyz=\"" + axis +
             "\"/><limit lower=\"0\" upper=\"0.05\" effort=\"1\" velocity=\"1\"/></joint>";
    };
    xml += link("coxa") + link("femur") + link("tibia") +
           link("foot", "<collision><geometry><sphere radius=\"0.01\"/></geometry></collision>");
    xml += joint("joint0", "revolute", "base", "coxa", "0.1 0.2 0", coxa_axis);
    xml += joint("joint1", "revolute", leg + "_coxa", "femur", "0 0 -0.05", "-1 0 0");
    if (extensions) {
      xml += link("femur_inner") + link("tibia_inner");
      xml += joint("ext0", "prismatic", leg + "_femur", "femur_inner", "0 0 0", "0 0 -1");
      xml += joint("joint2", "revolute", leg + "_femur_inner", "tibia", "0 0 -0.2", "-1 0 0");
      xml += joint("ext1", "prismatic", leg + "_tibia", "tibia_inner", "0 0 0", "0 0 -1");
      xml += "<joint name=\"" + leg + "_foot_joint\" type=\"fixed\"><parent link=\"" + leg +
             "_tibia_inner\"/><child link=\"" + leg +
             "_foot\"/><origin xyz=\"0 0 -0.29\"/></joint>";
    } else {
      xml += joint("joint2", "revolute", leg + "_femur", "tibia", "0 0 -0.2", "-1 0 0");
      xml += "<joint name=\"" + leg + "_foot_joint\" type=\"fixed\"><parent link=\"" + leg +
             "_tibia\"/><child link=\"" + leg + "_foot\"/><origin xyz=\"0 0 -0.29\"/></joint>";
    }
  }
  return xml + "</robot>";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(UrdfLoader, ReadsAnyQuadrupedWithTheDyretNames) {
  const RobotModel model = parseRobotModel(quadruped(), "quad.urdf");
  EXPECT_EQ(model.name(), "quad");
  EXPECT_NEAR(model.leg(Leg::kBackLeft).lengths.coxa_offset_mm, 50.0, 1e-9);
  EXPECT_NEAR(model.leg(Leg::kBackLeft).lengths.femur_mm, 200.0, 1e-9);
  EXPECT_NEAR(model.leg(Leg::kBackLeft).lengths.tibia_mm, 300.0, 1e-9);
  EXPECT_NEAR(model.leg(Leg::kFrontRight).femur_extension.max_mm, 50.0, 1e-9);

  // Fixed-length legs: no extension joints, extension range [0, 0].
  const RobotModel fixed = parseRobotModel(quadruped("0 1 0", false), "fixed.urdf");
  EXPECT_EQ(fixed.leg(Leg::kFrontLeft).femur_extension_joint, -1);
  EXPECT_EQ(fixed.leg(Leg::kFrontLeft).tibia_extension.max_mm, 0.0);

  // A coxa axis pointing the other way is recorded as a sign, not rejected.
  const RobotModel flipped = parseRobotModel(quadruped("0 -1 0"), "flipped.urdf");
  EXPECT_EQ(flipped.leg(Leg::kFrontLeft).coxa_axis_sign, -1.0);
}

struct BadUrdf {
  const char* name;
  std::string xml;
  const char* expected;  // part of the message
};

TEST(UrdfLoader, BadFilesGiveTheReason) {
  const std::vector<BadUrdf> cases = {
      {"empty", "", "empty"},
      {"blank", "  \n\t", "empty"},
      {"binary", std::string("<robot\0>", 8), "not a text file"},
      {"malformed xml", "<robot name=\"x\"><link name=\"a\"></robot>", "invalid URDF"},
      {"no robot element", "<thing/>", "robot"},
      {"revolute without limits",
       "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\">"
       "<parent link=\"a\"/><child link=\"b\"/></joint></robot>",
       "does not specify limits"},
      {"unknown parent",
       "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\">"
       "<parent link=\"nope\"/><child link=\"b\"/></joint></robot>",
       "nope"},
      {"bad number", replaced(quadruped(), "0 0 -0.05", "0 zero 0"), "zero"},
      {"not a quadruped (one link)", "<robot name=\"r\"><link name=\"a\"/></robot>",
       "not a DyRET-style quadruped"},
      {"missing a leg", replaced(quadruped(), "bl_joint1", "bl_jointX"), "bl_joint1"},
      {"prismatic where revolute",
       replaced(quadruped(), "fl_joint1\" type=\"revolute", "fl_joint1\" type=\"prismatic"),
       "must be revolute"},
      {"coxa pitching", quadruped("1 0 0"), "coxa joint axis"},
      {"no foot", replaced(quadruped(), "<sphere radius=\"0.01\"/>", "<box size=\"1 1 1\"/>"),
       "no foot"},
      {"nan mass", replaced(quadruped(), "<mass value=\"1\"/>", "<mass value=\"nan\"/>"),
       "mass [nan] is not a float"},
      {"negative mass", replaced(quadruped(), "<mass value=\"1\"/>", "<mass value=\"-2\"/>"),
       "link 'base': mass -2 kg"},
      {"lower above upper",
       replaced(quadruped(), "<limit lower=\"0\" upper=\"0.05\"", "<limit lower=\"0.05\" upper=\"0\""),
       "lower 0.05 and upper 0"},
  };
  for (const auto& c : cases) {
    try {
      parseRobotModel(c.xml, "case.urdf");
      ADD_FAILURE() << c.name << ": expected ModelError";
    } catch (const ModelError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("case.urdf"), std::string::npos) << c.name << ": " << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": one line";
    }
  }
}

TEST(UrdfLoader, MissingFileIsAModelError) {
  EXPECT_THROW(loadRobotModel("/nonexistent/robot.urdf"), ModelError);
}

}  // namespace
}  // namespace dyret
