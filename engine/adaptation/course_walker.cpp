#include "engine/adaptation/course_walker.h"

namespace dyret {

SimulatedCourseWalker::SimulatedCourseWalker(const RobotModel& model, const RobotRevision& robot,
                                             std::shared_ptr<const Course> course,
                                             std::uint64_t seed)
    : model_(model), robot_(robot), course_(std::move(course)), seed_(seed) {}

CourseWalk SimulatedCourseWalker::walk(const GaitParams& gait, const Morphology& morphology,
                                       const EvaluationProtocol& protocol) {
  EvaluationEnvironment environment;
  robot_.applyTo(environment.sim);
  environment.course = course_;
  environment.course_start_m = position_m_;
  environment.terrain_seed = seed_;
  environment.sense_terrain = true;
  // Each walk its own noise, from the run's seed and the walk's number alone.
  const std::uint64_t noise_seed = seed_ * 1000003ULL + static_cast<std::uint64_t>(++walks_);
  const EvaluationResult result = evaluateInSimulation(model_, robot_.candidate(gait, morphology),
                                                       protocol, environment, noise_seed);
  CourseWalk walk;
  walk.fell = result.status == EvaluationStatus::kFell;
  // From the walk itself, which a fall ends but keeps.
  for (const WalkMeasurement& w : result.walks) {
    walk.distance_m += w.distance_m;
    walk.duration_s += w.duration_s;
    walk.energy_j += w.energy_j;
    if (w.terrain) {
      walk.roughness_mse_mm2 = w.terrain->roughness_mse_mm2;
      walk.hardness = w.terrain->hardness;
    }
  }
  if (result.status == EvaluationStatus::kOk) {
    walk.cost_of_transport = result.cost_of_transport;
  }
  position_m_ += walk.distance_m;
  return walk;
}

std::string SimulatedCourseWalker::surfaceHere() const {
  return course_->surfaceAt(0.0, position_m_).name;
}

}  // namespace dyret
