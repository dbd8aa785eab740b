// The physics setups this build has (each engine, and Bullet with each servo drive), for tests
// that run on each of them.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "engine/sim/physics_engine.h"
#include "engine/sim/sim_config.h"

namespace dyret::test {

/// An engine and, for Bullet, how its servos are driven.
struct PhysicsSetup {
  PhysicsEngine engine{PhysicsEngine::kBullet};
  ServoDrive servo_drive{ServoDrive::kSolverMotor};

  void applyTo(SimConfig& sim) const {
    sim.physics = engine;
    sim.servo_drive = servo_drive;
  }
  /// "bullet", "bullet_torque", "mujoco": test names and failures show it.
  std::string name() const {
    std::string text = physicsEngineName(engine);
    if (servo_drive == ServoDrive::kJointTorque)
      text += "_torque";
    return text;
  }
};

inline void PrintTo(const PhysicsSetup& setup, std::ostream* os) {
  *os << setup.name();
}

inline std::vector<PhysicsSetup> builtPhysicsSetups() {
  std::vector<PhysicsSetup> setups = {{PhysicsEngine::kBullet, ServoDrive::kSolverMotor},
                                      {PhysicsEngine::kBullet, ServoDrive::kJointTorque}};
  if (physicsEngineBuilt(PhysicsEngine::kMujoco))
    setups.push_back({PhysicsEngine::kMujoco, ServoDrive::kSolverMotor});
  return setups;
}

/// For INSTANTIATE_TEST_SUITE_P.
inline std::string physicsSetupTestName(const ::testing::TestParamInfo<PhysicsSetup>& setup) {
  return setup.param.name();
}

}  // namespace dyret::test
