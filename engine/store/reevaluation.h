#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"
#include "engine/evo/evaluation_backend.h"
#include "engine/store/run_store.h"

namespace dyret {

/// Evaluating one individual of a DyRET run again, N times with new noise seeds, optionally in
/// another environment than the run's.
struct ReevaluationRequest {
  std::int64_t individual{0};
  int times{10};
  /// The index of the first evaluation: evaluations first ... first + times - 1 are made, with
  /// the noise seeds of their indices, so a re-evaluation done in parts has the samples of one.
  int first{0};
  std::optional<Surface> surface;   ///< the run's when empty
  std::optional<double> voltage_v;  ///< the run's when empty
  std::string protocol;             ///< the run's when empty
  bool deterministic{false};        ///< no evaluation noise (the run's own setting otherwise)
  std::optional<Calibration> calibration;  ///< the run's when empty
  std::optional<PhysicsEngine> physics;    ///< the run's when empty
};

struct Reevaluation {
  EvaluationEnvironment environment;
  std::optional<Calibration> calibration;  ///< the one walked with, if any
  std::string protocol;
  std::string environment_json;  ///< as each sample records it (environment and protocol)
  std::vector<ObjectiveSpec> objectives;
  std::vector<EvaluationOutcome> outcomes;  ///< one per evaluation, as any DyRET backend reports
  /// The objective values per objective, over the evaluations.
  std::vector<std::vector<double>> samples() const;
};

/// The environment JSON each sample of `request` records (its surface, voltage, protocol, noise
/// and calibration), checked as reevaluate() checks it, without walking: which samples a run
/// already holds for a request. @throws ConfigError as reevaluate()
std::string reevaluationEnvironment(const RunStore& store, const ReevaluationRequest& request);

/// Re-evaluates an individual in simulation and records every sample in the run (kind
/// "reevaluation"). Results do not depend on when or how often it is called: evaluation i has
/// the noise seed 1000003 (i + 1) + individual.
/// @throws ConfigError for a test-problem run, an unknown individual or protocol, a voltage
/// outside 10..16 V
Reevaluation reevaluate(RunStore& store, const ReevaluationRequest& request);

}  // namespace dyret
