#include "engine/eval/cross_engine.h"

#include <algorithm>
#include <cmath>

#include "engine/eval/physics_factory.h"

namespace dyret {

namespace {

constexpr double kSpeedFloorMPerMin = 0.1;
constexpr double kStabilityFloor = 0.05;

}  // namespace

double relativeDifference(double a, double b, double floor) {
  const double scale = std::max({std::abs(a), std::abs(b), floor});
  return std::abs(a - b) / scale;
}

double engineDisagreement(const EvaluationResult& a, const EvaluationResult& b) {
  if (a.status != b.status)
    return 1.0;
  return relativeDifference(a.speed_m_per_min, b.speed_m_per_min, kSpeedFloorMPerMin);
}

EngineAgreement evaluateInBothEngines(const RobotModel& model, const Candidate& candidate,
                                      const EvaluationProtocol& protocol,
                                      const EvaluationEnvironment& environment,
                                      std::uint64_t noise_seed) {
  requirePhysicsEngine(PhysicsEngine::kMujoco, "--physics both");
  EngineAgreement agreement;
  EvaluationEnvironment in_engine = environment;
  in_engine.sim.physics = PhysicsEngine::kBullet;
  agreement.bullet = evaluateInSimulation(model, candidate, protocol, in_engine, noise_seed);
  in_engine.sim.physics = PhysicsEngine::kMujoco;
  agreement.mujoco = evaluateInSimulation(model, candidate, protocol, in_engine, noise_seed);
  agreement.speed_difference = relativeDifference(
      agreement.bullet.speed_m_per_min, agreement.mujoco.speed_m_per_min, kSpeedFloorMPerMin);
  agreement.stability_difference =
      relativeDifference(agreement.bullet.stability, agreement.mujoco.stability, kStabilityFloor);
  agreement.disagreement = engineDisagreement(agreement.bullet, agreement.mujoco);
  return agreement;
}

}  // namespace dyret
