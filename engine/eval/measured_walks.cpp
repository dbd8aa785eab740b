#include "engine/eval/measured_walks.h"

#include "engine/eval/batch_evaluator.h"

namespace dyret {

std::vector<EvaluationResult> walkMeasuredCell(const RobotModel& model, const MeasuredWalks& walks,
                                               const MeasuredCell& cell,
                                               EvaluationEnvironment environment, int seeds,
                                               int threads, const Calibration* calibration) {
  walks.robot.applyTo(environment.sim);
  environment.surface = cell.surface;
  environment.voltage_v = cell.voltage_v;
  if (calibration != nullptr) {
    applyCalibration(*calibration, environment);
  }
  std::vector<BatchItem> batch;
  for (int s = 0; s < seeds; ++s) {
    batch.push_back({cell.candidate, static_cast<std::uint64_t>(s + 1)});
  }
  return evaluateBatch(model, batch, *findProtocol(walks.protocol), environment, threads);
}

}  // namespace dyret
