// The physics-settings table: a setting equal to the reference has no error, a coarser one is
// measured against it cell by cell, the solver reports the iterations it used, the early stop
// really stops early, and servos as joint torques walk the gait the solver's motors walk.
#include "engine/eval/physics_settings_comparison.h"

#include <gtest/gtest.h>

#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

EvaluationProtocol shortWalk() {
  EvaluationProtocol walk = *findProtocol("final");
  walk.timeout_s = 1.5;
  return walk;
}

TEST(PhysicsSettingsComparison, TheReferenceItselfHasNoErrorAndACoarserStepIsMeasured) {
  const std::vector<ConvergenceCell> cells = {{"short, base", test::preset("p2-base"), 14.8}};
  const PhysicsSetting reference{"fine", 1.0 / 500.0, 20, 0.0, false};
  const std::vector<PhysicsSetting> settings = {
      {"default", 1.0 / 250.0, 10, 0.0, false},
      {"same as the reference", 1.0 / 500.0, 20, 0.0, false},
  };
  const PhysicsSettingsComparison table = comparePhysicsSettings(
      test::dyretModel(), cells, shortWalk(), test::labCarpet(), settings, reference, 2, 2);
  ASSERT_EQ(table.rows.size(), 2U);
  ASSERT_EQ(table.cell_names.size(), 1U);
  EXPECT_EQ(table.cell_names[0], "short, base 15 V");
  const PhysicsSettingRow& same = table.rows[1];
  EXPECT_EQ(same.worst_speed_rel_err, 0.0);
  EXPECT_EQ(same.worst_stability_rel_err, 0.0);
  EXPECT_EQ(same.worst_speed_rel_err_upper95, 0.0);
  EXPECT_EQ(same.cells_apart, 0);
  // All iterations, but for steps where nothing pushes (a residual of exactly 0 stops it too).
  EXPECT_LE(same.iterations_per_step, 20.0);
  EXPECT_GT(same.iterations_per_step, 19.5);
  const PhysicsSettingRow& coarse = table.rows[0];
  EXPECT_GT(coarse.worst_speed_rel_err + coarse.worst_stability_rel_err, 0.0);
  EXPECT_DOUBLE_EQ(coarse.worst_speed_rel_err, coarse.cell_speed[0].rel_err);
  ASSERT_EQ(coarse.cell_speed.size(), 1U);
  EXPECT_TRUE(coarse.cell_speed[0].has_interval);
  EXPECT_DOUBLE_EQ(coarse.worst_speed_rel_err_upper95, coarse.cell_speed[0].rel_err_upper95);
  EXPECT_GE(coarse.worst_speed_rel_err_upper95, coarse.worst_speed_rel_err);
  EXPECT_GE(table.reference_speed_scatter[0], 0.0);
  EXPECT_LE(coarse.iterations_per_step, 10.0);
  EXPECT_GT(coarse.iterations_per_step, 9.5);
  EXPECT_EQ(coarse.steps_per_s.size(), 2U);  // one per round
  EXPECT_EQ(coarse.speedup_median, 1.0);     // the default against itself
  // The finer setting does twice the steps for the same walk: slower per simulated second.
  EXPECT_LT(same.speedup_median, 1.0);
  EXPECT_GT(table.reference_speed[0], 0.5);
}

TEST(PhysicsSettingsComparison, AResidualThresholdStopsTheSolverEarly) {
  EvaluationEnvironment environment = test::labCarpet();
  const PhysicsSetting loose{"loose", 1.0 / 250.0, 10, 1e-3, false};
  loose.applyTo(environment.sim);
  const EvaluationResult r = evaluateInSimulation(test::dyretModel(), test::preset("p2-base"),
                                                  shortWalk(), environment, 1);
  ASSERT_GT(r.sim_steps, 0);
  EXPECT_LT(double(r.solver_iterations) / double(r.sim_steps), 9.0);
  EXPECT_GE(r.solver_iterations, r.sim_steps);  // at least one iteration a step
}

TEST(PhysicsSettingsComparison, ServosAsJointTorquesWalkTheP2GaitsAsTheSolversMotorsDo) {
  const EvaluationProtocol walk = *findProtocol("p3");
  for (const char* gait : {"p2-base", "p2-extended"}) {
    const auto speed = [&](ServoDrive drive) {
      EvaluationEnvironment environment = test::labCarpet();
      environment.sim.servo_drive = drive;
      const EvaluationResult r =
          evaluateInSimulation(test::dyretModel(), test::preset(gait), walk, environment, 1);
      EXPECT_EQ(r.status, EvaluationStatus::kOk) << gait;
      return r.speed_m_per_min;
    };
    const double motors = speed(ServoDrive::kSolverMotor);
    const double torques = speed(ServoDrive::kJointTorque);
    EXPECT_LT(relativeDifference(torques, motors), 0.03) << gait << ": " << torques << " against "
                                                         << motors << " m/min";
  }
}

}  // namespace
}  // namespace dyret
