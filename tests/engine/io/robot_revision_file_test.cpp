#include "engine/io/robot_revision_file.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/model/urdf_loader.h"
#include "engine/sim/servo_model.h"

namespace dyret {
namespace {

TEST(RobotRevisionFile, TheBundledRevisionsAreTheRobotsOfTheThesis) {
  const RobotRevision r2018 = resolveRobotRevision("dyret-2018");
  EXPECT_EQ(r2018.name, "dyret-2018");
  for (const ServoSpec* servo : r2018.servos) {
    EXPECT_EQ(servo->name, "MX-64AT");
  }
  EXPECT_EQ(r2018.limits.femur, (ExtensionRange{0, 25}));
  EXPECT_EQ(r2018.limits.tibia, (ExtensionRange{0, 95}));
  EXPECT_EQ(r2018.rules.ground, GroundHeightRule::thesis());
  EXPECT_EQ(r2018.rules.rear_leg_offset_mm, -30.0);
  EXPECT_EQ(r2018.control_rate_hz, 30.0);
  EXPECT_EQ(r2018.rules.fixed_lift_duration, 0.1);  // groundPercentGoal = 0.90 until 2018-10
  EXPECT_EQ(r2018.tallMorphology().leg(Leg::kBackLeft), (LegExtension{20.0, 76.0}));

  const RobotRevision r2019 = resolveRobotRevision("dyret-2019");
  EXPECT_EQ(r2019.servos[0]->name, "MX-64AT");  // the MX-64 is the same motor
  EXPECT_EQ(r2019.servos[1]->name, "MX-106");
  EXPECT_EQ(r2019.servos[2]->name, "MX-106");
  EXPECT_EQ(r2019.limits.femur, (ExtensionRange{0, 50}));
  EXPECT_EQ(r2019.rules.ground, GroundHeightRule::dyret2019());
  EXPECT_EQ(r2019.rules.rear_leg_offset_mm, 0.0);
  EXPECT_EQ(r2019.control_rate_hz, 50.0);
  EXPECT_FALSE(r2019.rules.fixed_lift_duration.has_value());
  // The terrain sensors came with the 2019 robot.
  EXPECT_FALSE(r2018.sensors.sensesTerrain());
  EXPECT_TRUE(r2019.sensors.sensesTerrain());
  EXPECT_EQ(r2018.sensors.imu_rate_hz, 100.0);
  try {
    r2018.requireTerrainSensors("--sense-terrain");
    ADD_FAILURE();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("--sense-terrain: the robot dyret-2018 has no foot "
                        "force sensors and no terrain camera"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(r2019.requireTerrainSensors("--sense-terrain"));
  // The gains each build's software wrote: P2's Protocol 1.0 registers, the 2019 node's.
  EXPECT_NEAR(r2018.servo_p_gains[0], protocol2PGainFromProtocol1(86), 1e-9);
  EXPECT_NEAR(r2018.servo_p_gains[1], protocol2PGainFromProtocol1(32), 1e-9);
  EXPECT_NEAR(r2018.servo_p_gains[2], protocol2PGainFromProtocol1(36), 1e-9);
  EXPECT_EQ(r2019.servo_p_gains, (std::array<double, 3>{1024, 844, 844}));
  EXPECT_TRUE(std::filesystem::equivalent(r2019.urdfPath(), bundledRobotUrdf()));
  EXPECT_EQ(r2018.urdfPath().filename(), "dyret-2018.urdf");
}

// A revision's URDF carries its servos' masses: dyret-2018's femur and knee servos are MX-64AT
// (0.1295 kg on an FR05-H101 bracket of 0.016 kg) where dyret-2019 has MX-106T (0.158 on 0.018).
TEST(RobotRevisionFile, EachRevisionsRobotWeighsWhatItsServosWeigh) {
  const RobotModel model2018 = loadRobotModel(resolveRobotRevision("dyret-2018").urdfPath());
  const RobotModel model2019 = loadRobotModel(resolveRobotRevision("dyret-2019").urdfPath());
  const double lighter_per_leg = 2 * (0.158 - 0.1295) + 2 * (0.018 - 0.016);
  EXPECT_NEAR(model2019.totalMassKg() - model2018.totalMassKg(), 4 * lighter_per_leg, 1e-9);
  EXPECT_NEAR(model2018.totalMassKg(), 4.942, 1e-9);
  // Nothing else differs: the same links and joints.
  ASSERT_EQ(model2018.links().size(), model2019.links().size());
  for (std::size_t i = 0; i < model2018.joints().size(); ++i) {
    EXPECT_EQ(model2018.joints()[i].name, model2019.joints()[i].name);
    EXPECT_TRUE(model2018.joints()[i].origin.isApprox(model2019.joints()[i].origin));
  }
}

TEST(RobotRevisionFile, ARevisionSetsTheSimulationsServosAndRate) {
  SimConfig sim;
  resolveRobotRevision("dyret-2018").applyTo(sim);
  EXPECT_EQ(sim.servos[1], &kMx64at);
  EXPECT_EQ(sim.control_rate_hz, 30.0);
  EXPECT_NEAR(sim.servo_p_gain_femur, protocol2PGainFromProtocol1(32), 1e-9);
  EXPECT_NEAR(sim.servoPGain(2), protocol2PGainFromProtocol1(36), 1e-9);
  // A revision's IMU and motion-capture rates are the simulation's.
  RobotRevision slow = resolveRobotRevision("dyret-2018");
  slow.sensors.imu_rate_hz = 50.0;
  slow.sensors.imu_noise_sigma = 0.0;
  slow.applyTo(sim);
  EXPECT_EQ(sim.imu_rate_hz, 50.0);
  EXPECT_EQ(sim.imu_noise_sigma, 0.0);
  const Candidate c = resolveRobotRevision("dyret-2018").candidate(HighLevelGait{}, Morphology{});
  EXPECT_EQ(c.rear_leg_offset_mm, -30.0);
  EXPECT_EQ(c.ground, GroundHeightRule::thesis());
  EXPECT_EQ(c.rules().fixed_lift_duration, 0.1);
  // A gait file's own ground rule wins.
  const Candidate own = resolveRobotRevision("dyret-2018")
                            .candidate(HighLevelGait{}, Morphology{}, GroundHeightRule::fixed(-450));
  EXPECT_EQ(own.ground, GroundHeightRule::fixed(-450));
}

std::string revisionText(const std::string& replace, const std::string& with) {
  std::string text =
      "format: dyret-robot/1\n"
      "name: test\n"
      "urdf: dyret/dyret.urdf\n"
      "servos: {coxa: MX-64AT, femur: MX-106, tibia: MX-106}\n"
      "femur_extension_mm: [0, 25]\n"
      "tibia_extension_mm: [0, 95]\n"
      "controller: {ground_height_mm: thesis, rear_leg_offset_mm: -30, control_rate_hz: 30}\n";
  if (!replace.empty()) {
    const auto at = text.find(replace);
    EXPECT_NE(at, std::string::npos) << replace;
    text.replace(at, replace.size(), with);
  }
  return text;
}

TEST(RobotRevisionFile, BadFilesAreRefusedNamingTheLineAndField) {
  const std::filesystem::path robots = resourceDir() / "robots";
  EXPECT_NO_THROW(parseRobotRevision(revisionText("", ""), "r.yaml", robots));
  struct Case {
    std::string replace, with, message;
  };
  const std::vector<Case> cases = {
      {"dyret-robot/1", "dyret-robot/9", "r.yaml:1: format: unknown format version"},
      {"femur: MX-106", "femur: MX-28", "r.yaml:4: servos.femur: 'MX-28' is not a servo"},
      {"[0, 25]", "[0, 60]",
       "r.yaml:5: femur_extension_mm: [0, 60] mm is outside the URDF's [0, 50]"},
      {"[0, 95]", "[10, 5]", "r.yaml:6: tibia_extension_mm: [10, 5] is not a range"},
      {"[0, 95]", "7", "r.yaml:6: tibia_extension_mm: expected [min, max]"},
      {"ground_height_mm: thesis", "ground_height_mm: flat",
       "controller.ground_height_mm: expected thesis or dyret2019"},
      {"rear_leg_offset_mm: -30", "rear_leg_offset_mm: -300",
       "controller.rear_leg_offset_mm: -300 is outside"},
      {"control_rate_hz: 30", "control_rate_hz: 0", "controller.control_rate_hz: 0 is outside"},
      {"control_rate_hz: 30", "control_rate_hz: 30, fixed_lift_duration: 0.7",
       "controller.fixed_lift_duration: 0.7 is outside (0, 0.5)"},
      {"urdf: dyret/dyret.urdf", "urdf: nowhere.urdf", "r.yaml:3: urdf:"},
      {"name: test\n", "name: test\ncolour: red\n", "colour"},
      {"servos: {coxa: MX-64AT, ", "servos: {", "r.yaml:4: servos.coxa: missing"},
      {"name: test\n", "name: test\nservo_p_gain: {protocol: 3, coxa: 1, femur: 1, tibia: 1}\n",
       "r.yaml:3: servo_p_gain.protocol: expected 1"},
      {"name: test\n", "name: test\nservo_p_gain: {protocol: 1, coxa: 300, femur: 1, tibia: 1}\n",
       "r.yaml:3: servo_p_gain.coxa: 300 is not a register value 0..254"},
      {"name: test\n", "name: test\nservo_p_gain: {protocol: 2, coxa: 1, femur: 1.5, tibia: 1}\n",
       "servo_p_gain.femur: 1.5 is not a register value 0..16383"},
      {"name: test\n", "name: test\nservo_p_gain: {protocol: 2, coxa: 1, femur: 1}\n",
       "servo_p_gain.tibia: missing"},
      {"name: test\n", "name: test\nsensors: {imu_hz: 0}\n",
       "r.yaml:3: sensors.imu_hz: 0 is outside"},
      {"name: test\n", "name: test\nsensors: {imu_noise: -1}\n",
       "sensors.imu_noise: -1 is outside"},
      {"name: test\n", "name: test\nsensors: {terrain_camera: maybe}\n", "sensors.terrain_camera"},
      {"name: test\n", "name: test\nsensors: {lidar: true}\n", "lidar"},
  };
  for (const Case& c : cases) {
    try {
      parseRobotRevision(revisionText(c.replace, c.with), "r.yaml", robots);
      ADD_FAILURE() << "accepted: " << c.with;
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos)
          << error.what() << "\n  expected: " << c.message;
    }
  }
}

TEST(RobotRevisionFile, AnUnknownNameSaysWhatIsKnown) {
  try {
    resolveRobotRevision("dyret-2017");
    ADD_FAILURE();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("--robot: 'dyret-2017' is neither a robot revision "
                                             "(dyret-2018, dyret-2019) nor a revision file"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace dyret
