// The bundled robot, the gait presets and the lab carpet, as the evaluation tests use them.
#pragma once

#include <string>

#include "engine/eval/evaluation.h"
#include "engine/io/gait_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/model/supply_voltage.h"
#include "tests/support/test_paths.h"

namespace dyret::test {

inline const RobotModel& dyretModel() {
  static const RobotModel model = loadRobotModel(bundledUrdf());
  return model;
}

inline Candidate preset(const std::string& name) {
  const GaitFile file = loadGaitFile(gaitPreset(name));
  return Candidate{file.gait, file.morphology, file.groundRule()};
}

inline EvaluationEnvironment labCarpet() {
  EvaluationEnvironment environment;
  environment.surface = *findSurfacePreset("lab-carpet");
  environment.voltage_v = kNominalSupplyV;
  return environment;
}

/// A gait the robot cannot follow: 300 mm steps at 2 Hz with the feet 25 ms in the air, on
/// dyret-2018's tall legs (20 / 76 mm) and rear-leg offset; walked with weakRobotAt10V() it falls
/// in either engine. At 1.75 Hz it still falls in Bullet, and MuJoCo's robot walks it on.
inline Candidate unfollowableGait(double wag_y_mm = HighLevelGait{}.wag_amplitude_y_mm,
                                  double frequency_hz = 2.0) {
  HighLevelGait wild;
  wild.step_length_mm = 300;
  wild.frequency_hz = frequency_hz;
  wild.step_height_mm = 100;
  wild.lift_duration = 0.05;
  wild.wag_amplitude_y_mm = wag_y_mm;
  return Candidate{wild, Morphology::uniform(20.0, 76.0, MorphologyLimits{}), {}, -30.0};
}

/// Lab carpet at 10 V with dyret-2018's servos (MX-64AT everywhere) and pose rate.
inline EvaluationEnvironment weakRobotAt10V() {
  EvaluationEnvironment environment = labCarpet();
  environment.voltage_v = 10.0;
  environment.sim.servos = {&kMx64at, &kMx64at, &kMx64at};
  environment.sim.control_rate_hz = 30.0;
  return environment;
}

}  // namespace dyret::test
