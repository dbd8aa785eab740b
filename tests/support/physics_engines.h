// The physics engines this build has, for tests that run on each of them.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <vector>

#include "engine/sim/physics_engine.h"

namespace dyret {

// Test names and failures show the engine's name.
inline void PrintTo(PhysicsEngine engine, std::ostream* os) {
  *os << physicsEngineName(engine);
}

namespace test {

inline std::vector<PhysicsEngine> builtPhysicsEngines() {
  std::vector<PhysicsEngine> engines;
  for (PhysicsEngine engine : {PhysicsEngine::kBullet, PhysicsEngine::kMujoco}) {
    if (physicsEngineBuilt(engine))
      engines.push_back(engine);
  }
  return engines;
}

/// For INSTANTIATE_TEST_SUITE_P: "bullet", "mujoco".
inline std::string physicsEngineTestName(const ::testing::TestParamInfo<PhysicsEngine>& engine) {
  return physicsEngineName(engine.param);
}

}  // namespace test
}  // namespace dyret
