#include "engine/eval/physics_factory.h"

#include "engine/core/error.h"
#include "engine/sim/bullet_world.h"
#ifdef DYRET_WITH_MUJOCO
#include "engine/mujoco/mujoco_world.h"
#endif

namespace dyret {

void requirePhysicsEngine(PhysicsEngine engine, const std::string& where) {
  if (!physicsEngineBuilt(engine)) {
    throw ConfigError(where + ": this build has no " + physicsEngineName(engine) +
                      " (install libmujoco-dev and build again)");
  }
}

std::unique_ptr<PhysicsWorld> makePhysicsWorld(const RobotModel& model,
                                               const Morphology& morphology, const Surface& surface,
                                               std::uint64_t terrain_seed, const SimConfig& config,
                                               const Eigen::Isometry3d& base_pose,
                                               const std::array<LegAngles, 4>& initial_angles) {
  requirePhysicsEngine(config.physics, "physics");
#ifdef DYRET_WITH_MUJOCO
  if (config.physics == PhysicsEngine::kMujoco) {
    return std::make_unique<MujocoWorld>(model, morphology, surface, terrain_seed, config,
                                         base_pose, initial_angles);
  }
#endif
  return std::make_unique<BulletWorld>(model, morphology, surface, terrain_seed, config, base_pose,
                                       initial_angles);
}

std::unique_ptr<PhysicsWorld> makePhysicsWorld(const RobotModel& model,
                                               const Morphology& morphology,
                                               std::shared_ptr<const CourseGround> ground,
                                               const SimConfig& config,
                                               const Eigen::Isometry3d& base_pose,
                                               const std::array<LegAngles, 4>& initial_angles) {
  requirePhysicsEngine(config.physics, "physics");
#ifdef DYRET_WITH_MUJOCO
  if (config.physics == PhysicsEngine::kMujoco) {
    return std::make_unique<MujocoWorld>(model, morphology, std::move(ground), config, base_pose,
                                         initial_angles);
  }
#endif
  return std::make_unique<BulletWorld>(model, morphology, std::move(ground), config, base_pose,
                                       initial_angles);
}

}  // namespace dyret
