#pragma once

#include <atomic>
#include <memory>

#include "engine/evo/evaluation_backend.h"
#include "engine/evo/experiment.h"
#include "engine/hw/hardware_robot.h"
#include "engine/hw/operator.h"
#include "engine/eval/robot_backend.h"
#include "engine/hw/supervisor.h"
#include "engine/store/run_store.h"

namespace dyret::hw {

/// What the person running the robot may set beyond the experiment: the temperature gates and
/// what the robot does after a fall.
struct SupervisorSettings {
  double overheat_c{70.0};
  double cooldown_to_c{50.0};
  bool limp_after_fall{true};
};

/// Evolution on a robot: each request is one supervised evaluation, one after the other (there
/// is one robot). Leg-length changes are slow, so the run orders evaluations to keep them small.
/// Owns the robot connection, the operator and the supervisor.
class SupervisedRobotBackend : public EvaluationBackend {
 public:
  SupervisedRobotBackend(const ExperimentConfig& config, const RobotModel& model,
                         std::unique_ptr<RobotBackend> robot, std::unique_ptr<Operator> op,
                         const std::atomic<bool>* emergency_stop,
                         const SupervisorSettings& settings = {});

  std::string name() const override { return robot_->name(); }
  bool reconfigurationIsSlow() const override { return true; }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override;

  /// Connects to the robot at `ports` and supervises it. @throws HardwareError naming the port
  static std::unique_ptr<SupervisedRobotBackend> connect(
      const ExperimentConfig& config, const RobotModel& model, const HardwarePorts& ports,
      const HardwareOptions& options, std::unique_ptr<Operator> op,
      const std::atomic<bool>* emergency_stop, const SupervisorSettings& settings = {});

  /// Records gate events in the run's store from now on, and the attempts a stop or kill
  /// interrupted (the individuals still to evaluate after a resume). `also` hears every event
  /// the store records, after it is recorded (a supervisor's event log).
  void attachToRun(RunStore& store, const std::vector<std::int64_t>& resumed_in_flight,
                   SupervisorEventSink also = {});
  Supervisor& supervisor() { return *supervisor_; }

  /// The supervisor's settings for an experiment: its protocol and voltage, the default gates.
  static SupervisorOptions optionsFor(const ExperimentConfig& config);

 private:
  ExperimentConfig config_;
  std::unique_ptr<RobotBackend> robot_;
  std::unique_ptr<Operator> operator_;
  SupervisorEventSink sink_;
  std::unique_ptr<Supervisor> supervisor_;
};

}  // namespace dyret::hw
