// engine/eval: the robot's terrain sensors in simulation: the depth camera's roughness at 6 fps
// and the foot force sensors' hardness at 100 Hz, computed as the robot computes them
// (engine/terrain).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "engine/eval/terrain_reading.h"
#include "engine/sim/depth_camera.h"
#include "engine/sim/physics_world.h"
#include "engine/terrain/force_hardness.h"

namespace dyret {

/// The camera and the force sensors on the simulated robot, sampled after every physics step.
class SimulatedTerrainSensors {
 public:
  /// @param seed the depth noise's stream (apart from every other noise of the evaluation)
  explicit SimulatedTerrainSensors(std::uint64_t seed, DepthCameraSpec camera = {});
  void afterStep(const PhysicsWorld& world, const PhysicsState& state);
  /// The readings published since the last call.
  std::vector<TerrainReading> take();

 private:
  DepthCameraSpec camera_;
  std::mt19937_64 depth_noise_;
  ForceHardnessExtractor forces_;
  std::array<Eigen::Vector3d, 4> force_sum_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int force_steps_{0};
  double next_frame_s_{0.0};
  double next_force_s_{0.0};
  std::uint64_t frame_index_{0};
  std::vector<TerrainReading> readings_;
};

}  // namespace dyret
