#pragma once

#include <cstdint>

#include "engine/eval/evaluation.h"
#include "engine/eval/protocol.h"
#include "engine/gait/candidate.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// One gait walked in both physics engines with the same protocol, environment and noise seed,
/// and how far the two walks disagree. A gait that only one simulator lets walk well exploits
/// that simulator: what the robot will do is the question neither answers alone.
struct EngineAgreement {
  EvaluationResult bullet;
  EvaluationResult mujoco;
  /// |a - b| / max(|a|, |b|): 0 when they agree, 1 when one walks and the other does not (speed
  /// below 0.1 m/min counts as 0.1, so two standstills agree).
  double speed_difference{0.0};
  double stability_difference{0.0};
  /// The speed's difference, or 1 when one engine's walk was invalid or fell and the other's not:
  /// what a transferability objective or constraint reads.
  double disagreement{0.0};
};

/// The relative difference |a - b| / max(|a|, |b|, floor).
double relativeDifference(double a, double b, double floor);

/// How far apart two walks of one gait are: their relative speed difference (below 0.1 m/min
/// counts as 0.1), or 1 when one is invalid or fell and the other not.
double engineDisagreement(const EvaluationResult& a, const EvaluationResult& b);

/// Walks the candidate in Bullet and in MuJoCo.
/// @throws ConfigError when this build has no MuJoCo
EngineAgreement evaluateInBothEngines(const RobotModel& model, const Candidate& candidate,
                                      const EvaluationProtocol& protocol,
                                      const EvaluationEnvironment& environment,
                                      std::uint64_t noise_seed);

}  // namespace dyret
