#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "engine/sim/physics_world.h"

namespace dyret {

/// A world in the engine SimConfig::physics names, on one surface.
/// @throws ConfigError when this build has not that engine
std::unique_ptr<PhysicsWorld> makePhysicsWorld(const RobotModel& model,
                                               const Morphology& morphology, const Surface& surface,
                                               std::uint64_t terrain_seed, const SimConfig& config,
                                               const Eigen::Isometry3d& base_pose,
                                               const std::array<LegAngles, 4>& initial_angles);
/// The same on the ground of a course.
std::unique_ptr<PhysicsWorld> makePhysicsWorld(const RobotModel& model,
                                               const Morphology& morphology,
                                               std::shared_ptr<const CourseGround> ground,
                                               const SimConfig& config,
                                               const Eigen::Isometry3d& base_pose,
                                               const std::array<LegAngles, 4>& initial_angles);
/// @throws ConfigError naming `where` (an option, a config key) when this build has not `engine`
void requirePhysicsEngine(PhysicsEngine engine, const std::string& where);

}  // namespace dyret
