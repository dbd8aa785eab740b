#include "engine/eval/evaluation.h"

#include <chrono>
#include <cmath>

#include "engine/core/format.h"
#include "engine/eval/fall_rule.h"
#include "engine/eval/objectives.h"
#include "engine/eval/protocol_runner.h"
#include "engine/eval/simulation_backend.h"
#include "engine/gait/gait_planner.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/kinematics/leg_kinematics.h"
#include "engine/kinematics/robot_ik.h"

namespace dyret {

std::string_view statusName(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::kOk:
      return "ok";
    case EvaluationStatus::kFell:
      return "fell";
    case EvaluationStatus::kInvalid:
      return "invalid";
  }
  return "invalid";
}

std::string_view walkEndName(WalkEnd end) {
  switch (end) {
    case WalkEnd::kDistance:
      return "distance";
    case WalkEnd::kTimeout:
      return "timeout";
    case WalkEnd::kFall:
      return "fall";
  }
  return "timeout";
}

namespace {

/// A simulated evaluation needs no hooks; this one only tells a stage observer where it is.
class StageHooks : public ProtocolHooks {
 public:
  explicit StageHooks(const EvaluationStageObserver& observer) : observer_(observer) {}
  void enter(ProtocolStage stage, WalkDirection direction) override {
    if (observer_) {
      observer_(stage, direction);
    }
  }

 private:
  const EvaluationStageObserver& observer_;
};

}  // namespace

EvaluationResult evaluateInSimulation(const RobotModel& model, const Candidate& candidate,
                                      const EvaluationProtocol& protocol,
                                      const EvaluationEnvironment& environment,
                                      std::uint64_t noise_seed, const EvaluationObserver& observer,
                                      const EvaluationStageObserver& stage_observer) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  const auto invalid = [&](const std::string& reason) {
    EvaluationResult result;
    result.status = EvaluationStatus::kInvalid;
    result.reason = reason;
    result.stability = kFallenStability;
    result.wall_s = elapsed();
    return result;
  };
  // A robot that cannot stand in the gait's rest pose is not walked.
  const auto rest = ProtocolRunner::restFeet(candidate);
  for (Leg leg : kAllLegs) {
    const LegGeometry geometry =
        LegGeometry::fromModel(model.leg(leg).lengths, candidate.morphology.leg(leg));
    if (!solveLegIk(leg, rest[std::size_t(legIndex(leg))], geometry, LegJointLimits{-10.0, 10.0})
             .reachable()) {
      return invalid("the rest pose is out of reach: leg " + std::string(legCode(leg)));
    }
  }
  // The strict rule: a gait with any foot target out of reach is not walked at all.
  if (environment.strict_reachability) {
    const GaitPlanner planner(candidate.gait, candidate.morphology, candidate.rules());
    const GaitAnalysis analysis = analyzeGait(planner, legGeometries(model, candidate.morphology),
                                              environment.voltage_v, 200);
    if (!analysis.reachable) {
      const auto& u = *analysis.first_unreachable;
      return invalid("foot target out of reach: leg " + std::string(legCode(u.leg)) +
                     " at phase " + formatFixed(u.gait_phase, 3));
    }
  }

  const FallRule fall_rule(protocol.fall_tilt_rad);
  SimulationBackend robot(model, candidate, environment, noise_seed, fall_rule, observer);
  StageHooks hooks(stage_observer);
  ProtocolRunner runner(robot, model, protocol, hooks, environment.keep_samples);
  runner.setJointAngles(robot.startAngles());
  EvaluationResult result = runner.run(candidate).result;
  result.sim_steps = robot.physicsSteps();
  result.solver_iterations = robot.solverIterations();
  result.wall_s = elapsed();
  return result;
}

}  // namespace dyret
