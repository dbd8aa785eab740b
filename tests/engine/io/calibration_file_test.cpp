#include "engine/io/calibration_file.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace dyret {
namespace {

Calibration sample() {
  Calibration c;
  c.robot = "dyret-2018";
  c.fitted_on = "p2-measured.yaml";
  c.surfaces["lab-carpet"].friction = 0.61234567890123;
  c.surfaces["lab-carpet"].contact_stiffness_n_per_m = 21000.5;
  c.surfaces["garage-concrete"].friction = 0.2;
  c.servo_backlash_rad = 0.0042;
  c.servo_friction_nm = 0.125;
  return c;
}

TEST(CalibrationFile, RoundTripsEveryValueExactly) {
  const Calibration c = sample();
  EXPECT_EQ(parseCalibration(formatCalibration(c), "c.yaml"), c);
  Calibration bare;
  bare.robot = "dyret-2019";
  EXPECT_EQ(parseCalibration(formatCalibration(bare), "c.yaml"), bare);
  Calibration friction_only = bare;  // either servo key may come alone
  friction_only.servo_friction_nm = 0.3;
  EXPECT_EQ(parseCalibration(formatCalibration(friction_only), "c.yaml"), friction_only);
  Calibration with_rotors = bare;  // fitted with the servos' rotor inertia
  with_rotors.servo_rotor_inertia = true;
  EXPECT_EQ(parseCalibration(formatCalibration(with_rotors), "c.yaml"), with_rotors);
  SimConfig sim;
  applyCalibration(with_rotors, sim);
  EXPECT_TRUE(sim.servo_rotor_inertia);
}

TEST(CalibrationFile, AppliesToItsSurfacesAndTheServos) {
  const Calibration c = sample();
  Surface carpet = *findSurfacePreset("lab-carpet");
  Surface ice = *findSurfacePreset("ice");
  const Surface ice_before = ice;
  applyCalibration(c, carpet);
  applyCalibration(c, ice);
  EXPECT_EQ(carpet.friction, 0.61234567890123);
  EXPECT_EQ(carpet.contact_stiffness_n_per_m, 21000.5);
  EXPECT_EQ(ice.friction, ice_before.friction);  // not named: unchanged
  SimConfig sim;
  applyCalibration(c, sim);
  EXPECT_EQ(sim.servo_backlash_rad, 0.0042);
  EXPECT_EQ(sim.servo_friction_nm, 0.125);
}

TEST(CalibrationFile, BadFilesAreRefusedNamingTheLineAndField) {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"format: dyret-calibration/2\nrobot: r\n", "c.yaml:1: format: unknown format version"},
      {"format: dyret-calibration/1\n", "robot: missing"},
      {"format: dyret-calibration/1\nrobot: r\nsurfaces: {lab-carpet: {friction: 9}}\n",
       "c.yaml:3: surfaces.lab-carpet.friction: 9 is outside [0.01, 3]"},
      {"format: dyret-calibration/1\nrobot: r\nsurfaces: {lab-carpet: {grip: 1}}\n",
       "surfaces.lab-carpet.grip: unknown key"},
      {"format: dyret-calibration/1\nrobot: r\nsurfaces: [1]\n",
       "c.yaml:3: surfaces: expected a map"},
      {"format: dyret-calibration/1\nrobot: r\nsim: {servo_backlash_rad: -1}\n",
       "sim.servo_backlash_rad: -1 is outside [0, 0.1]"},
      {"format: dyret-calibration/1\nrobot: r\nsim: {servo_friction_nm: 7}\n",
       "c.yaml:3: sim.servo_friction_nm: 7 is outside [0, 5]"},
      {"format: dyret-calibration/1\nrobot: r\nsim: {servo_rotor_inertia: 0.01}\n",
       "c.yaml:3: sim.servo_rotor_inertia: expected true or false"},
      {"format: dyret-calibration/1\nrobot: r\nsim: {time_step_s: 1}\n",
       "sim.time_step_s: unknown key"},
      {"format: dyret-calibration/1\nrobot: r\ncolour: red\n", "c.yaml:3: colour: unknown key"},
  };
  for (const Case& c : cases) {
    try {
      parseCalibration(c.text, "c.yaml");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos)
          << error.what() << "\n  expected: " << c.message;
    }
  }
}

}  // namespace
}  // namespace dyret
