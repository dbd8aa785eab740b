#include "engine/eval/calibration_fit.h"

#include <gtest/gtest.h>

#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

/// The base gait measured much slower than the simulation walks it on the lab carpet.
MeasuredWalks slowBaseWalk() {
  MeasuredWalks walks;
  walks.protocol = "p4";
  MeasuredCell cell;
  cell.condition = "carpet";
  cell.label = "base";
  cell.candidate = test::preset("p2-base");
  cell.surface = test::labCarpet().surface;
  cell.voltage_v = 15.0;
  cell.n = 10;
  cell.mean_m_per_min = 2.0;
  cell.min_m_per_min = 1.9;
  cell.max_m_per_min = 2.1;
  walks.cells = {cell};
  return walks;
}

TEST(CalibrationFit, NamesItsParameters) {
  EXPECT_EQ(parseCalibrationParameter("friction"), CalibrationParameter::kFriction);
  EXPECT_EQ(parseCalibrationParameter("contact_stiffness"), CalibrationParameter::kContactStiffness);
  EXPECT_EQ(parseCalibrationParameter("servo_backlash"), CalibrationParameter::kServoBacklash);
  EXPECT_FALSE(parseCalibrationParameter("gravity"));
}

TEST(CalibrationFit, LowersTheLossAndIsTheSameAtAnyThreadCount) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  CalibrationFitOptions options;
  options.fit = {CalibrationParameter::kFriction};
  options.seeds = 2;
  options.max_evaluations = 6;
  options.threads = 1;
  const CalibrationFit one = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  options.threads = 2;
  const CalibrationFit two = fitCalibration(test::dyretModel(), slowBaseWalk(), noisy, options);
  EXPECT_EQ(one.calibration, two.calibration);
  EXPECT_EQ(one.loss, two.loss);
  EXPECT_LT(one.loss, one.start_loss);
  EXPECT_GE(one.objective_evaluations, 2);
  EXPECT_LE(one.objective_evaluations, 6);
  ASSERT_TRUE(one.calibration.surfaces.at("lab-carpet").friction);
  EXPECT_NE(*one.calibration.surfaces.at("lab-carpet").friction, test::labCarpet().surface.friction);
  // The loss it reports is the loss of the calibration it returns.
  EXPECT_EQ(calibrationLoss(test::dyretModel(), slowBaseWalk(), noisy, one.calibration, 2, 1),
            one.loss);
}

}  // namespace
}  // namespace dyret
