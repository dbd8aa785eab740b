#include "engine/robot_run/hardware_backend.h"

#include <chrono>

#include "engine/robot_run/interrupted_attempts.h"

namespace dyret::hw {

SupervisorOptions SupervisedRobotBackend::optionsFor(const ExperimentConfig& config) {
  SupervisorOptions o;
  if (auto p = findProtocol(config.protocol))
    o.protocol = *p;
  o.voltage_v = config.voltage_v;
  return o;
}

SupervisedRobotBackend::SupervisedRobotBackend(const ExperimentConfig& config,
                                               const RobotModel& model,
                                               std::unique_ptr<RobotBackend> robot,
                                               std::unique_ptr<Operator> op,
                                               const std::atomic<bool>* emergency_stop,
                                               const SupervisorSettings& settings)
    : config_(config), robot_(std::move(robot)), operator_(std::move(op)) {
  SupervisorOptions options = optionsFor(config);
  options.limits.overheat_c = settings.overheat_c;
  options.limits.cooldown_to_c = settings.cooldown_to_c;
  options.limp_after_fall = settings.limp_after_fall;
  if (!robot_->realTime())
    options.cooldown_poll_s = 0.0;
  supervisor_ = std::make_unique<Supervisor>(
      *robot_, model, *operator_, options,
      [this](EventKind kind, std::int64_t id, const std::string& text) {
        if (sink_)
          sink_(kind, id, text);
      },
      emergency_stop);
}

std::unique_ptr<SupervisedRobotBackend> SupervisedRobotBackend::connect(
    const ExperimentConfig& config, const RobotModel& model, const HardwarePorts& ports,
    const HardwareOptions& options, std::unique_ptr<Operator> op,
    const std::atomic<bool>* emergency_stop, const SupervisorSettings& settings) {
  return std::make_unique<SupervisedRobotBackend>(
      config, model, std::make_unique<HardwareRobot>(model, ports, options), std::move(op),
      emergency_stop, settings);
}

void SupervisedRobotBackend::attachToRun(RunStore& store,
                                         const std::vector<std::int64_t>& resumed_in_flight,
                                         SupervisorEventSink also) {
  sink_ = [&store, also = std::move(also)](EventKind kind, std::int64_t id,
                                           const std::string& text) {
    store.recordEvent(kind, id, text);
    if (also)
      also(kind, id, text);
  };
  recordInterruptedAttempts(store, resumed_in_flight, *operator_);
}

void SupervisedRobotBackend::evaluate(
    const std::vector<EvaluationRequest>& requests,
    const EvaluationDone& done) {
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    const Candidate candidate = config_.genome.decode(requests[i].genes);
    int attempts = 0;
    const EvaluationResult result =
        supervisor_->evaluate(candidate, requests[i].individual_id, &attempts);
    EvaluationOutcome outcome = dyretOutcome(result, config_);
    outcome.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.measurements["attempts"] = double(attempts);
    if (!done(i, outcome)) {
      return;
    }
  }
}

}  // namespace dyret::hw
