#include "engine/mujoco/mujoco_world.h"

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cstring>

#include "engine/mujoco/mjcf_writer.h"
#include "engine/sim/rigid_bodies.h"
#include "engine/sim/surface.h"
#include "tests/support/rest_pose.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::restAngles;

/// The MJCF compiled on its own: the robot's mass and its parts as the URDF has them.
TEST(MujocoWorld, TheCompiledModelHasTheRobotsMassBodiesAndServos) {
  const Morphology tall = Morphology::fractionOfRange(0.8, MorphologyLimits{});
  std::vector<int> body_of_link;
  const auto bodies = splitIntoBodies(dyretModel(), tall, false, body_of_link);
  const std::string xml = writeMjcf(dyretModel(), bodies, WorldGround(Surface{}, 1), SimConfig{});
  char error[1000] = "";
  mjVFS* vfs = new mjVFS;
  mj_defaultVFS(vfs);
  ASSERT_EQ(mj_makeEmptyFileVFS(vfs, "t.xml", int(xml.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, "t.xml")], xml.data(), xml.size());
  mjModel* m = mj_loadXML("t.xml", vfs, error, sizeof error);
  mj_deleteVFS(vfs);
  delete vfs;
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nbody, int(bodies.size()) + 1);  // and the world
  EXPECT_NEAR(m->body_subtreemass[0], dyretModel().totalMassKg(), 1e-6);
  EXPECT_EQ(m->nu, 12);  // a motor per servo; the extensions are baked in
  EXPECT_EQ(m->nv, 6 + 12);
  EXPECT_DOUBLE_EQ(m->opt.timestep, SimConfig{}.time_step_s);
  mj_deleteModel(m);
}

TEST(MujocoWorld, ContactParametersAreTheSurfacesSpringPerKilogramOverAFoot) {
  Surface carpet;
  carpet.contact_stiffness_n_per_m = 3.0e4;
  carpet.contact_damping_n_s_per_m = 1.0e3;
  carpet.friction = 0.8;
  const MujocoContact c = mujocoContact(carpet, 1.5, 1.0 / 250.0);
  EXPECT_EQ(c.friction, 0.8);
  // With a constant impedance d the contact is K / m scaled by (1 - d) / d.
  const double k_per_kg = c.stiffness_per_kg * c.impedance / (1.0 - c.impedance);
  EXPECT_NEAR(k_per_kg * 1.5, 3.0e4, 1e-6);
  EXPECT_NEAR(c.damping_per_kg * c.impedance / (1.0 - c.impedance) * 1.5, 1.0e3, 1e-9);
}

/// A spring stiffer than the step resolves is damped so that one step removes at most half of
/// its penetration; the bundled surfaces are as they are at the default step.
TEST(MujocoWorld, AContactStifferThanTheStepResolvesIsDampedToHalfItsPenetrationAStep) {
  Surface hard;
  hard.contact_stiffness_n_per_m = 1.0e6;
  hard.contact_damping_n_s_per_m = 1.0e3;
  const auto newtons = [](const MujocoContact& c, double per_kg) {
    return per_kg * c.impedance / (1.0 - c.impedance) * 1.5;
  };
  const double dt = 1.0 / 250.0;
  const MujocoContact c = mujocoContact(hard, 1.5, dt);
  EXPECT_NEAR(newtons(c, c.stiffness_per_kg), 1.0e6, 1e-3);  // the spring is as asked
  const double damping = newtons(c, c.damping_per_kg);
  EXPECT_NEAR(damping, dt * 1.0e6, 1e-6);
  EXPECT_NEAR(dt * 1.0e6 / (damping + dt * 1.0e6), 0.5, 1e-12);
  // A step fine enough resolves it as asked.
  const MujocoContact fine = mujocoContact(hard, 1.5, 1.0e-4);
  EXPECT_NEAR(newtons(fine, fine.damping_per_kg), 1.0e3, 1e-9);
  for (const Surface& s : surfacePresets()) {
    const MujocoContact preset = mujocoContact(s, 1.5, SimConfig{}.time_step_s);
    EXPECT_NEAR(newtons(preset, preset.damping_per_kg), s.contact_damping_n_s_per_m, 1e-6)
        << s.name;
  }
}

/// The heightfield's rows and columns are the ground's: each foot rests on the height the
/// ground reports under it.
TEST(MujocoWorld, FeetRestOnTheRoughGroundsHeights) {
  Surface gravel = Surface{};
  gravel.name = "bumpy";
  gravel.roughness_rms_m = 0.01;
  gravel.roughness_wavelength_m = 0.2;
  const Morphology morphology;
  const auto angles = restAngles(morphology);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(dyretModel(), morphology, angles, 0.05);
  MujocoWorld world(dyretModel(), morphology, gravel, 3, SimConfig{}, base, angles);
  world.setJointTargets(angles);
  for (int i = 0; i < 500; ++i)
    world.step();
  const auto feet = world.footPositions();
  double foot_radius = 0.0;
  for (const Link& link : dyretModel().links()) {
    for (const Shape& shape : link.collisions) {
      if (shape.type == Shape::Type::kSphere)
        foot_radius = shape.size.x();
    }
  }
  // On bumps a quadruped may rest on three feet; those touching are at the ground's height.
  int touching = 0;
  for (int l = 0; l < 4; ++l) {
    if (!world.state().feet[l].in_contact)
      continue;
    ++touching;
    EXPECT_NEAR(feet[l].z() - foot_radius, world.groundHeightAt(feet[l].x(), feet[l].y()), 0.003)
        << "leg " << l;
  }
  EXPECT_GE(touching, 3);
}

TEST(MujocoWorld, ItsModelIsWrittenForInspection) {
  const Morphology morphology;
  const auto angles = restAngles(morphology);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(dyretModel(), morphology, angles);
  const MujocoWorld world(dyretModel(), morphology, Surface{}, 1, SimConfig{}, base, angles);
  EXPECT_NE(world.mjcf().find("<freejoint"), std::string::npos);
  EXPECT_NE(world.mjcf().find("type=\"plane\""), std::string::npos);
}

}  // namespace
}  // namespace dyret
