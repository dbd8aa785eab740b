// Where an experiment's evaluations walk: its surface, voltage and robot, and its calibration on
// top when it has one.
#include "engine/evo/experiment.h"

#include <gtest/gtest.h>

#include "engine/sim/surface.h"

namespace dyret {
namespace {

TEST(Experiment, TheEnvironmentCarriesTheCalibration) {
  ExperimentConfig config;
  config.surface = *findSurfacePreset("lab-carpet");
  config.voltage_v = 12.0;
  const EvaluationEnvironment plain = environmentOf(config);
  EXPECT_EQ(plain.surface.friction, config.surface.friction);
  EXPECT_EQ(plain.voltage_v, 12.0);
  EXPECT_EQ(plain.sim.servo_backlash_rad, 0.0);

  Calibration calibration;
  calibration.robot = config.robot.name;
  calibration.surfaces["lab-carpet"].friction = 0.3;
  calibration.surfaces["lab-carpet"].contact_stiffness_n_per_m = 2.0e4;
  calibration.servo_backlash_rad = 0.005;
  config.calibration = calibration;
  const EvaluationEnvironment calibrated = environmentOf(config);
  EXPECT_EQ(calibrated.surface.friction, 0.3);
  EXPECT_EQ(calibrated.surface.contact_stiffness_n_per_m, 2.0e4);
  EXPECT_EQ(calibrated.surface.contact_damping_n_s_per_m, config.surface.contact_damping_n_s_per_m);
  EXPECT_EQ(calibrated.sim.servo_backlash_rad, 0.005);

  // A calibration of another surface leaves this one as its preset says.
  config.surface = *findSurfacePreset("concrete");
  EXPECT_EQ(environmentOf(config).surface.friction, config.surface.friction);
}

}  // namespace
}  // namespace dyret
