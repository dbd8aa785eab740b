#include "engine/sim/physics_world.h"

#include <gtest/gtest.h>

#include "engine/eval/physics_factory.h"
#include "engine/sim/imu_model.h"
#include "engine/sim/servo_model.h"
#include "tests/support/physics_engines.h"
#include "tests/support/rest_pose.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::restAngles;

std::unique_ptr<PhysicsWorld> standingWorld(const Morphology& morphology,
                                            const SimConfig& config) {
  const auto angles = restAngles(morphology);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(dyretModel(), morphology, angles);
  auto world = makePhysicsWorld(dyretModel(), morphology, *findSurfacePreset("lab-carpet"), 1,
                                config, base, angles);
  world->setJointTargets(angles);
  return world;
}

/// Every test runs in each engine the build has: the world's contract is the engines' shared one.
class PhysicsWorldOnEachEngine : public ::testing::TestWithParam<test::PhysicsSetup> {
 protected:
  SimConfig engineConfig() const {
    SimConfig config{};
    GetParam().applyTo(config);
    return config;
  }
};

TEST_P(PhysicsWorldOnEachEngine, StandsTenSecondsInTheRestPoseWithoutDrifting) {
  for (const Morphology& morphology :
       {Morphology{}, Morphology::fractionOfRange(0.8, MorphologyLimits{})}) {
    auto world = standingWorld(morphology, engineConfig());
    const double steps_per_s = 1.0 / world->config().time_step_s;
    for (int i = 0; i < steps_per_s * 0.5; ++i) {
      world->step();
    }
    const Eigen::Vector3d settled = world->state().base_pose.translation();
    for (int i = 0; i < steps_per_s * 10; ++i) {
      world->step();
    }
    const PhysicsState& s = world->state();
    EXPECT_LT((s.base_pose.translation() - settled).head<2>().norm(), 0.01);
    EXPECT_LT(std::abs(s.base_pose.translation().z() - settled.z()), 0.01);
    EXPECT_LT(tiltOf(s.base_pose.linear()), 0.02);
    EXPECT_FALSE(s.body_on_ground);
    for (const FootReading& foot : s.feet) {
      EXPECT_TRUE(foot.in_contact);
    }
    // The feet carry the robot's weight.
    double vertical = 0.0;
    for (const FootReading& foot : s.feet) {
      vertical += foot.force_n.z();
    }
    EXPECT_NEAR(vertical, dyretModel().totalMassKg() * 9.81,
                0.1 * dyretModel().totalMassKg() * 9.81);
  }
}

TEST_P(PhysicsWorldOnEachEngine, StandsOnACoursesPatchesAndReportsItsGround) {
  Course course;
  course.strips = {{*findSurfacePreset("concrete"), 0.6}, {*findSurfacePreset("gravel"), 5.0}};
  const auto ground = makeCourseGround(course, 0.5, 2);  // gravel from 0.1 m ahead of the body
  const Morphology morphology;
  const auto angles = restAngles(morphology);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(dyretModel(), morphology, angles, 0.04);
  const auto world_in_engine = makePhysicsWorld(dyretModel(), morphology, ground, engineConfig(), base, angles);
  PhysicsWorld& world = *world_in_engine;
  world.setJointTargets(angles);
  for (int i = 0; i < 500; ++i) {
    world.step();
  }
  const PhysicsState& s = world.state();
  EXPECT_LT(tiltOf(s.base_pose.linear()), 0.05);
  EXPECT_FALSE(s.body_on_ground);
  // On the gravel's bumps (12 mm rms) a stiff four-legged stance may leave one foot over a dip,
  // and MuJoCo's soft contact lets a foot creep down a bump's slope: three feet at least. (On flat
  // ground all four carry the weight, above.)
  int touching = 0;
  for (const FootReading& foot : s.feet) {
    touching += foot.in_contact ? 1 : 0;
  }
  EXPECT_GE(touching, 3);
  // The front feet stand on the gravel's bumps, the rear ones on flat concrete.
  const auto feet = world.footPositions();
  EXPECT_EQ(ground->patchAt(feet[0].x(), feet[0].y()).surface.name, "gravel");
  EXPECT_EQ(ground->patchAt(feet[3].x(), feet[3].y()).surface.name, "concrete");
  for (double y : {-1.0, 0.1, 0.35, 2.0}) {
    EXPECT_EQ(world.groundHeightAt(0.1, y), ground->heightAt(0.1, y)) << y;
  }
  EXPECT_EQ(world.groundHeightRange().second, ground->max_height_m);
  const SceneSnapshot scene = world.snapshot();
  EXPECT_EQ(scene.surface.name, "concrete");  // under the robot's start
  ASSERT_EQ(scene.ground_patches.size(), 2U);
  EXPECT_EQ(scene.ground_patches[1].surface.name, "gravel");
  EXPECT_EQ(scene.ground_columns, ground->columns);
  EXPECT_EQ(scene.ground_heights_m, ground->heights_m);
}

TEST_P(PhysicsWorldOnEachEngine, ServoTorquesStayWithinTheTorqueSpeedLineAtEveryStep) {
  for (double voltage : {14.8, 11.0}) {
    SimConfig config = engineConfig();
    config.voltage_v = voltage;
    auto world = standingWorld(Morphology{}, config);
    auto targets = restAngles(Morphology{});
    for (int i = 0; i < 1500; ++i) {
      // Swing the legs hard to load the servos.
      if (i % 100 == 0) {
        for (auto& leg : targets) {
          leg.femur_rad += (i / 100 % 2 == 0 ? 0.4 : -0.4);
        }
        world->setJointTargets(targets);
      }
      world->step();
      for (const auto& leg : world->state().joints) {
        for (const JointReading& joint : leg) {
          ASSERT_LE(std::abs(joint.torque_nm), joint.max_torque_nm + 1e-4) << "step " << i;
        }
      }
    }
  }
}

// A servo's own settings (what the emulator's control tables hold) change how it moves: a
// Profile Velocity makes the setpoint creep, a lower P gain gives a softer servo, torque off none.
TEST_P(PhysicsWorldOnEachEngine, EachServosGainsProfileAndTorqueChangeItsMotion) {
  const auto coxaAfter = [this](const ServoSettings& fl_coxa, double seconds) {
    auto world = standingWorld(Morphology{}, engineConfig());
    world->setServoSettings(0, 0, fl_coxa);
    std::array<LegAngles, 4> targets = restAngles(Morphology{});
    const double start = world->state().joints[0][0].position_rad;
    targets[0].coxa_rad += 0.2;
    world->setJointTargets(targets);
    for (int i = 0; i < int(seconds / world->config().time_step_s); ++i)
      world->step();
    return std::pair{world->state().joints[0][0].position_rad - start,
                     world->state().joints[0][0].trajectory_rad - targets[0].coxa_rad + 0.2};
  };
  ServoSettings factory;
  factory.p_gain = 850.0;
  const auto [moved, setpoint] = coxaAfter(factory, 0.5);
  EXPECT_NEAR(moved, 0.2, 0.03);
  ServoSettings slow = factory;
  slow.profile_velocity_rad_per_s = 10 * 0.229 * 2.0 * 3.14159265358979 / 60.0;  // 10 units
  const auto [crept, slow_setpoint] = coxaAfter(slow, 0.5);
  EXPECT_NEAR(slow_setpoint, 0.5 * slow.profile_velocity_rad_per_s, 0.01);
  EXPECT_LT(crept, 0.5 * moved);
  ServoSettings limp = factory;
  limp.torque_on = false;
  EXPECT_LT(std::abs(coxaAfter(limp, 0.5).first), 0.05);
  ServoSettings soft = factory;
  soft.p_gain = 40.0;
  EXPECT_LT(coxaAfter(soft, 0.5).first, moved - 0.02);
}

// Gear friction is the gear train's, not the motor's: with the torque off it still holds the
// joints, so a limp robot stands on it where one without friction folds up.
TEST_P(PhysicsWorldOnEachEngine, GearFrictionHoldsUpALimpRobot) {
  const auto heightDrop = [this](double friction_nm) {
    SimConfig config = engineConfig();
    config.servo_friction_nm = friction_nm;
    auto world = standingWorld(Morphology{}, config);
    for (int i = 0; i < int(0.2 / config.time_step_s); ++i)
      world->step();
    const double settled = world->state().base_pose.translation().z();
    world->setTorqueEnabled(false);
    for (int i = 0; i < int(1.0 / config.time_step_s); ++i)
      world->step();
    return settled - world->state().base_pose.translation().z();
  };
  EXPECT_GT(heightDrop(0.0), 0.05);
  EXPECT_LT(heightDrop(3.0), 0.005);
}

// The rotor seen through the gears is most of a light link's inertia: with it a lifted tibia
// swings to a new goal more slowly, and still gets there.
TEST_P(PhysicsWorldOnEachEngine, RotorInertiaSlowsALiftedTibiasSwing) {
  const auto tibiaAfter = [this](bool rotor_inertia, double seconds) {
    SimConfig config = engineConfig();
    config.servo_rotor_inertia = rotor_inertia;
    const auto angles = restAngles(Morphology{});
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // held 10 cm up: the feet in the air
    base.translation().z() = standingBaseHeightM(dyretModel(), Morphology{}, angles) + 0.1;
    auto world = makePhysicsWorld(dyretModel(), Morphology{}, *findSurfacePreset("lab-carpet"), 1,
                                  config, base, angles);
    world->setJointTargets(angles);
    world->setBaseHeld(true);
    for (int i = 0; i < int(0.2 / config.time_step_s); ++i)
      world->step();
    const double start = world->state().joints[0][2].position_rad;
    auto targets = restAngles(Morphology{});
    targets[0].tibia_rad += 0.4;
    world->setJointTargets(targets);
    for (int i = 0; i < int(seconds / config.time_step_s); ++i)
      world->step();
    return world->state().joints[0][2].position_rad - start;
  };
  const double without = tibiaAfter(false, 0.04);
  const double with = tibiaAfter(true, 0.04);
  EXPECT_GT(without, 0.05);
  EXPECT_LT(with, 0.8 * without);
  EXPECT_NEAR(tibiaAfter(true, 1.0), 0.4, 0.05);
}

TEST_P(PhysicsWorldOnEachEngine, TheSameInputsGiveTheSameTrajectoryBitForBit) {
  auto a = standingWorld(Morphology{}, engineConfig());
  auto b = standingWorld(Morphology{}, engineConfig());
  auto targets = restAngles(Morphology{});
  targets[0].femur_rad += 0.3;
  a->setJointTargets(targets);
  b->setJointTargets(targets);
  for (int i = 0; i < 500; ++i) {
    a->step();
    b->step();
  }
  EXPECT_EQ(a->state().base_pose.matrix(), b->state().base_pose.matrix());
  EXPECT_EQ(a->state().joints[0][1].position_rad, b->state().joints[0][1].position_rad);
}

TEST_P(PhysicsWorldOnEachEngine, LegLengthsChangeAtTheActuatorSpeedWhenTheyAreJoints) {
  SimConfig config = engineConfig();
  config.extensions_as_joints = true;
  auto world = standingWorld(Morphology{}, config);
  world->setExtensionTargets(Morphology::uniform(10, 10, MorphologyLimits{}));
  const int steps = static_cast<int>(2.0 / config.time_step_s);
  for (int i = 0; i < steps; ++i) {
    world->step();
  }
  // About 1 mm/s: two seconds give about 2 mm.
  EXPECT_NEAR(world->state().extensions[0].femur_mm, 2.0, 0.5);
  EXPECT_NEAR(world->state().extensions[3].tibia_mm, 2.0, 0.5);
}

TEST_P(PhysicsWorldOnEachEngine, SnapshotHasTheRobotsShapesAndContacts) {
  auto world = standingWorld(Morphology{}, engineConfig());
  for (int i = 0; i < 100; ++i) {
    world->step();
  }
  const SceneSnapshot scene = world->snapshot();
  std::size_t visuals = 0;
  for (const Link& link : dyretModel().links()) {
    visuals += link.visuals.size();
  }
  EXPECT_EQ(scene.shapes.size(), visuals);
  EXPECT_GE(scene.contact_points.size(), 4U);
  // Feet are drawn at the ground.
  int feet = 0;
  for (const SceneShape& shape : scene.shapes) {
    if (shape.type == Shape::Type::kSphere) {
      EXPECT_NEAR(shape.pose.translation().z(), 0.0142, 0.003);
      ++feet;
    }
  }
  EXPECT_EQ(feet, 4);
}

// Bullet's servos as joint torques: a femur's torque is the DC motor's at the duty and at the
// speed the step starts with (explicit), the same motor the solver's rows are by default. The
// first step is a row: the joint's inertia is known once a step has run.
TEST(BulletServoDrive, AFemursJointTorqueIsTheMotorsTorqueAtTheSpeedTheStepStartsWith) {
  SimConfig config;
  config.servo_drive = ServoDrive::kJointTorque;
  auto world = standingWorld(Morphology{}, config);
  world->setBaseHeld(true);
  auto targets = restAngles(Morphology{});
  targets[0].femur_rad += 0.3;
  world->setJointTargets(targets);
  const ServoModel femur = servoModels(config.servos, config.voltage_v)[1];
  // The engine's axis may point either way: one sign fits every step.
  std::array<int, 2> fits{};
  for (int i = 0; i < 100; ++i) {
    const double speed = world->state().joints[0][1].velocity_rad_per_s;
    world->step();
    const JointReading& joint = world->state().joints[0][1];
    for (int s = 0; s < 2; ++s) {
      const double sign = s == 0 ? 1.0 : -1.0;
      fits[std::size_t(s)] +=
          std::abs(joint.torque_nm - sign * femur.torqueNm(joint.duty, sign * speed)) < 1e-9;
    }
  }
  EXPECT_EQ(std::max(fits[0], fits[1]), 99);
  // And it moved the leg towards the target, as the solver's motor does.
  EXPECT_NEAR(world->state().joints[0][1].position_rad, targets[0].femur_rad, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Setups, PhysicsWorldOnEachEngine, ::testing::ValuesIn(test::builtPhysicsSetups()),
                         test::physicsSetupTestName);

}  // namespace
}  // namespace dyret
