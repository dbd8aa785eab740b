#include "engine/eval/terrain_sensing.h"

namespace dyret {

SimulatedTerrainSensors::SimulatedTerrainSensors(std::uint64_t seed, DepthCameraSpec camera)
    : camera_(camera), depth_noise_(seed) {}

void SimulatedTerrainSensors::afterStep(const PhysicsWorld& world, const PhysicsState& state) {
  constexpr double kForcePeriodS = 0.01;  // the OptoForce sensors' 100 Hz
  // Each sample is the force averaged over its 10 ms (the sensor's own filtering, where one
  // physics step's contact impulse would be a spike no sensor sees).
  for (std::size_t leg = 0; leg < 4; ++leg) {
    force_sum_[leg] += state.feet[leg].force_n;
  }
  ++force_steps_;
  if (state.time_s + 1e-9 >= next_force_s_) {
    next_force_s_ += kForcePeriodS;
    // The robot's sensor order FL, FR, BR, BL is the project's leg order.
    std::optional<HardnessFeatures> published;
    for (int leg = 0; leg < 4; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      if (auto f = forces_.add(leg, force_sum_[l] / force_steps_)) {
        published = f;
      }
      force_sum_[l].setZero();
    }
    force_steps_ = 0;
    if (published) {
      readings_.push_back({state.time_s, std::nullopt, 0.0, published->front});
    }
  }
  if (state.time_s + 1e-9 >= next_frame_s_) {
    next_frame_s_ += 1.0 / camera_.rate_hz;
    const auto cloud = captureDepthFrame(world, state.base_pose, camera_, depth_noise_);
    PlaneFitOptions fit;
    fit.seed = ++frame_index_;  // each frame its own draws: the same run gives the same bits
    const RoughnessFeatures features = planeFitRoughness(cloud, fit);
    TerrainReading reading;
    reading.time_s = state.time_s;
    reading.roughness = features;
    reading.inlier_fraction =
        static_cast<double>(features.inliers) / (camera_.columns * camera_.rows);
    readings_.push_back(reading);
  }
}

std::vector<TerrainReading> SimulatedTerrainSensors::take() {
  std::vector<TerrainReading> taken = std::move(readings_);
  readings_.clear();
  return taken;
}

}  // namespace dyret
