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

}  // namespace dyret::test
