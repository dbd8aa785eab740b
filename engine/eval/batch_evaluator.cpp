#include "engine/eval/batch_evaluator.h"

#include "engine/core/parallel_for.h"

namespace dyret {

std::vector<EvaluationResult> evaluateBatch(const RobotModel& model,
                                            const std::vector<BatchItem>& items,
                                            const EvaluationProtocol& protocol,
                                            const EvaluationEnvironment& environment, int threads) {
  std::vector<EvaluationResult> results(items.size());
  parallelFor(items.size(), threads, [&](std::size_t i) {
    results[i] =
        evaluateInSimulation(model, items[i].candidate, protocol, environment, items[i].noise_seed);
  });
  return results;
}

}  // namespace dyret
