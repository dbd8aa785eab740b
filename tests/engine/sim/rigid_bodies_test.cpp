#include "engine/sim/rigid_bodies.h"

#include <gtest/gtest.h>

#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

using test::dyretModel;

// Each servo's rotor goes on the body its joint turns, about that joint's axis, and nowhere else.
TEST(RigidBodies, RotorInertiaGoesOnTheTurnedBodyAboutItsJointAxis) {
  std::vector<int> body_of_link;
  const std::vector<RigidBody> plain =
      splitIntoBodies(dyretModel(), Morphology{}, false, body_of_link);
  std::vector<RigidBody> with_rotors = plain;
  const LegServos servos{&kMx64at, &kMx106, &kMx106};
  addRotorInertiaToBodies(with_rotors, dyretModel(), servos);
  ASSERT_EQ(with_rotors.size(), plain.size());
  EXPECT_EQ(with_rotors[0].principal_inertia, plain[0].principal_inertia);  // the base
  int turned = 0;
  for (const auto& leg : dyretModel().legs()) {
    const int joints[3] = {leg.coxa_joint, leg.femur_joint, leg.tibia_joint};
    for (int j = 0; j < 3; ++j) {
      for (std::size_t b = 0; b < plain.size(); ++b) {
        if (plain[b].joint != joints[j]) {
          continue;
        }
        const Eigen::Vector3d axis = dyretModel().joints()[std::size_t(joints[j])].axis;
        const Eigen::Vector3d added = with_rotors[b].principal_inertia - plain[b].principal_inertia;
        EXPECT_NEAR(added.dot(axis.cwiseAbs()), servos[std::size_t(j)]->rotor_inertia_kg_m2, 1e-12);
        EXPECT_NEAR(added.norm(), servos[std::size_t(j)]->rotor_inertia_kg_m2, 1e-12);
        EXPECT_EQ(with_rotors[b].mass_kg, plain[b].mass_kg);
        ++turned;
      }
    }
  }
  EXPECT_EQ(turned, 12);
}

}  // namespace
}  // namespace dyret
