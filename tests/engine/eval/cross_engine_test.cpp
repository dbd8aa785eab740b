#include "engine/eval/cross_engine.h"

#include <gtest/gtest.h>

#include "engine/io/robot_revision_file.h"
#include "engine/sim/physics_engine.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::labCarpet;
using test::preset;

TEST(CrossEngine, RelativeDifferenceIsScaledByTheLargerValueOrTheFloor) {
  EXPECT_DOUBLE_EQ(relativeDifference(4.0, 3.0, 0.1), 0.25);
  EXPECT_DOUBLE_EQ(relativeDifference(-2.0, -1.0, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(relativeDifference(0.0, 0.05, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(relativeDifference(0.0, 0.0, 0.1), 0.0);
}

// The hand-designed P2 gaits walk alike in both engines on P2's robot; a very fast gait of tiny,
// quick steps (2 Hz, 120 mm, a 10 % lift) on the stiffer servos of dyret-2019 does not (68-79 %
// apart over noise seeds 1-3, `evaluate --physics both`): it lives on contact details that
// differ between the simulators, so it is flagged. (On dyret-2018's softer P2 gains the same
// gait is only 16 % apart: its servos cannot follow it in either engine.)
TEST(CrossEngine, TheP2GaitsAgreeAndAFastTinyStepGaitIsFlagged) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  constexpr double kTolerance = 0.10;
  // On the robot of P2.
  const RobotRevision robot = resolveRobotRevision("dyret-2018");
  EvaluationEnvironment environment = labCarpet();
  robot.applyTo(environment.sim);
  for (const char* name : {"p2-base", "p2-base-tall", "p2-extended"}) {
    const Candidate p2 = preset(name);
    const EngineAgreement a = evaluateInBothEngines(
        dyretModel(), robot.candidate(p2.gait, p2.morphology), *findProtocol("p3"), environment, 1);
    ASSERT_EQ(a.bullet.status, EvaluationStatus::kOk) << name;
    ASSERT_EQ(a.mujoco.status, EvaluationStatus::kOk) << name;
    EXPECT_LT(a.disagreement, kTolerance) << name << ": bullet " << a.bullet.speed_m_per_min
                                          << ", mujoco " << a.mujoco.speed_m_per_min;
  }
  HighLevelGait gait;
  gait.step_length_mm = 120;
  gait.step_height_mm = 40;
  gait.step_smoothing_mm = 20;
  gait.frequency_hz = 2.0;
  gait.lift_duration = 0.1;
  gait.wag_amplitude_x_mm = 0;
  gait.wag_amplitude_y_mm = 0;
  const RobotRevision robot2019 = resolveRobotRevision("dyret-2019");
  EvaluationEnvironment stiff = labCarpet();
  robot2019.applyTo(stiff.sim);
  const EngineAgreement a = evaluateInBothEngines(
      dyretModel(), robot2019.candidate(gait, Morphology{}), *findProtocol("p3"), stiff, 1);
  EXPECT_GT(a.disagreement, 3 * kTolerance)
      << "bullet " << a.bullet.speed_m_per_min << ", mujoco " << a.mujoco.speed_m_per_min;
}

// A hard, lightly damped floor (10^6 N/m, 10^3 N s/m): its spring is stiffer than MuJoCo's
// 4 ms step resolves, and before MuJoCo's contact was damped to remove at most half its
// penetration a step, the soft contact chattered and the feet crept back (here 0.71 m/min
// against Bullet's 4.40). Now they are 9.4 % apart.
TEST(CrossEngine, AHardLightlyDampedFloorWalksAlikeInBothEngines) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const RobotRevision robot = resolveRobotRevision("dyret-2018");
  EvaluationEnvironment environment = labCarpet();
  robot.applyTo(environment.sim);
  environment.surface.name = "hard-floor";
  environment.surface.friction = 0.2;
  environment.surface.contact_stiffness_n_per_m = 1.0e6;
  environment.surface.contact_damping_n_s_per_m = 1.0e3;
  const Candidate p2 = preset("p2-base");
  const EngineAgreement a = evaluateInBothEngines(
      dyretModel(), robot.candidate(p2.gait, p2.morphology), *findProtocol("p3"), environment, 1);
  ASSERT_EQ(a.bullet.status, EvaluationStatus::kOk);
  ASSERT_EQ(a.mujoco.status, EvaluationStatus::kOk);
  EXPECT_LT(a.disagreement, 0.15) << "bullet " << a.bullet.speed_m_per_min << ", mujoco "
                                  << a.mujoco.speed_m_per_min;
}

// One engine's robot falls, the other's walks on: as far apart as two walks can be.
TEST(CrossEngine, AFallInOneEngineOnlyIsTheWholeDisagreement) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco)) GTEST_SKIP() << "no MuJoCo in this build";
  const EngineAgreement a = evaluateInBothEngines(
      dyretModel(), test::unfollowableGait(HighLevelGait{}.wag_amplitude_y_mm, 1.75),
      *findProtocol("p3"), test::weakRobotAt10V(), 1);
  EXPECT_NE(a.bullet.status, a.mujoco.status);
  EXPECT_EQ(a.disagreement, 1.0);
}

}  // namespace
}  // namespace dyret
