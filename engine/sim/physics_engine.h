#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace dyret {

/// The physics engines a world can be built in.
enum class PhysicsEngine { kBullet, kMujoco };

/// "bullet" or "mujoco": the name on the command line, in configs and run files.
std::string physicsEngineName(PhysicsEngine engine);
std::optional<PhysicsEngine> parsePhysicsEngine(std::string_view name);
/// True when this build has the engine (MuJoCo needs libmujoco-dev at build time).
bool physicsEngineBuilt(PhysicsEngine engine);

}  // namespace dyret
