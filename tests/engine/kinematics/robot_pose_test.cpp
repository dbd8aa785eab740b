// The whole-robot forward kinematics against Bullet's: every visual shape of the bundled DyRET
// where a freshly built physics world (no step taken) puts it, for tilted bases, bent joints and
// extended legs.
#include "engine/kinematics/robot_pose.h"

#include <gtest/gtest.h>

#include <map>

#include "engine/sim/bullet_world.h"
#include "engine/sim/physics_world.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

TEST(RobotPose, EveryShapeIsWhereBulletPutsIt) {
  const RobotModel& model = test::dyretModel();
  const MorphologyLimits limits = MorphologyLimits::fromModel(model);
  struct Pose {
    Morphology morphology;
    std::array<LegAngles, 4> angles;
    Eigen::Isometry3d base;
  };
  Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
  tilted.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
  tilted.translation() = Eigen::Vector3d(0.4, -1.2, 0.5);
  const std::vector<Pose> poses = {
      {Morphology{}, {}, Eigen::Isometry3d::Identity()},
      {Morphology::uniform(20.0, 80.0, limits),
       {LegAngles{0.1, 0.3, -0.6}, LegAngles{-0.1, 0.2, -0.5}, LegAngles{0.05, -0.2, 0.4},
        LegAngles{0.0, 0.5, -1.0}},
       tilted},
  };
  for (const Pose& p : poses) {
    SimConfig config;
    const BulletWorld world(model, p.morphology, Surface{}, 1, config, p.base, p.angles);
    const SceneSnapshot bullet = world.snapshot();
    const std::vector<Eigen::Isometry3d> links = linkPoses(model, p.morphology, p.angles, p.base);
    std::map<int, int> next_visual;  // shapes of one link come in the link's order
    int compared = 0;
    for (const SceneShape& shape : bullet.shapes) {
      const int v = next_visual[shape.link]++;
      const Shape& visual = model.links()[std::size_t(shape.link)].visuals[std::size_t(v)];
      const Eigen::Isometry3d ours = links[std::size_t(shape.link)] * visual.origin;
      EXPECT_LT((ours.translation() - shape.pose.translation()).norm(), 1e-5)
          << model.links()[std::size_t(shape.link)].name;
      EXPECT_LT((ours.linear() - shape.pose.linear()).norm(), 1e-5)
          << model.links()[std::size_t(shape.link)].name;
      ++compared;
    }
    EXPECT_GT(compared, 20);
  }
}

}  // namespace
}  // namespace dyret
