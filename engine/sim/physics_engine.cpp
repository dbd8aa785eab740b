#include "engine/sim/physics_engine.h"

namespace dyret {

std::string physicsEngineName(PhysicsEngine engine) {
  return engine == PhysicsEngine::kMujoco ? "mujoco" : "bullet";
}

std::optional<PhysicsEngine> parsePhysicsEngine(std::string_view name) {
  if (name == "bullet")
    return PhysicsEngine::kBullet;
  if (name == "mujoco")
    return PhysicsEngine::kMujoco;
  return std::nullopt;
}

bool physicsEngineBuilt(PhysicsEngine engine) {
#ifdef DYRET_WITH_MUJOCO
  (void)engine;
  return true;
#else
  return engine == PhysicsEngine::kBullet;
#endif
}

}  // namespace dyret
