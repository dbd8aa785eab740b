#pragma once

#include <cstdint>
#include <vector>

#include "engine/eval/evaluation.h"

namespace dyret {

/// One candidate of a batch with the noise seed it is evaluated with.
struct BatchItem {
  Candidate candidate;
  std::uint64_t noise_seed{1};
};

/// Evaluates a batch on `threads` worker threads (1 = on the calling thread). Each evaluation
/// builds its own world, so results[i] is the same bit for bit at any thread count.
std::vector<EvaluationResult> evaluateBatch(const RobotModel& model,
                                            const std::vector<BatchItem>& items,
                                            const EvaluationProtocol& protocol,
                                            const EvaluationEnvironment& environment, int threads);

}  // namespace dyret
