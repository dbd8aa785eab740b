#include "engine/eval/batch_evaluator.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace dyret {

std::vector<EvaluationResult> evaluateBatch(const RobotModel& model,
                                            const std::vector<BatchItem>& items,
                                            const EvaluationProtocol& protocol,
                                            const EvaluationEnvironment& environment, int threads) {
  std::vector<EvaluationResult> results(items.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto work = [&] {
    try {
      for (std::size_t i = next++; i < items.size() && !failed; i = next++) {
        results[i] = evaluateInSimulation(model, items[i].candidate, protocol, environment,
                                          items[i].noise_seed);
      }
    } catch (...) {
      if (!failed.exchange(true)) {
        failure = std::current_exception();
      }
    }
  };
  const int workers =
      std::clamp(threads, 1, static_cast<int>(std::max<std::size_t>(items.size(), 1)));
  if (workers == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < workers; ++t) {
      pool.emplace_back(work);
    }
    for (auto& thread : pool) {
      thread.join();
    }
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  return results;
}

}  // namespace dyret
