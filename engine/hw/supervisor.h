#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "engine/core/error.h"
#include "engine/core/event_kind.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/protocol.h"
#include "engine/eval/protocol_runner.h"
#include "engine/hw/operator.h"
#include "engine/eval/robot_backend.h"
#include "engine/hw/safety_gates.h"
#include "engine/model/supply_voltage.h"

namespace dyret::hw {

/// The visible steps of one supervised evaluation.
enum class SupervisorStep {
  kSetLegLengths,
  kStartPose,
  kWaitReady,
  kWalk,
  kScore,
  kPausedAfterFall,
  kPausedAfterProblem,
  kCooldown,
};
std::string_view stepName(SupervisorStep step);

struct SupervisorOptions {
  EvaluationProtocol protocol;
  SafetyLimits limits;
  double voltage_v{kNominalSupplyV};
  bool limp_after_fall{true};    ///< false: hold the last pose
  double cooldown_poll_s{10.0};  ///< how often temperatures are read while cooling down
  int max_attempts{10};          ///< per individual, whatever the operator says
};

/// Where the supervisor's records go (the run store's events): kind, individual, message.
using SupervisorEventSink =
    std::function<void(EventKind kind, std::int64_t individual, const std::string& text)>;

/// The run stops here (operator's choice, emergency stop); the in-flight individual stays
/// unevaluated, so resuming evaluates it again.
class SupervisorStopped : public EvaluationStopped {
 public:
  using EvaluationStopped::EvaluationStopped;
};

/// Runs evaluations on a robot with a person watching: sets the leg lengths, then the protocol
/// runner walks the protocol (start pose, walk, back, score) with the supervisor's safety gates
/// and its operator as the runner's hooks; pauses on falls and problems and asks the operator;
/// every gate event is recorded.
class Supervisor : private ProtocolHooks {
 public:
  Supervisor(RobotBackend& robot, const RobotModel& model, Operator& op, SupervisorOptions options,
             SupervisorEventSink events, const std::atomic<bool>* emergency_stop = nullptr);

  /// Evaluates a candidate to a result (fallen, discarded and invalid results included).
  /// @throws SupervisorStopped when the operator stops or the emergency stop is pressed
  EvaluationResult evaluate(const Candidate& candidate, std::int64_t individual,
                            int* attempts_made = nullptr);

  SupervisorStep step() const { return step_; }
  /// The individual being evaluated (0 between evaluations); any thread.
  std::int64_t currentIndividual() const { return current_individual_; }
  /// The operator saw a fall (a button): the walk stops as if the IMU had seen it.
  void setFallSignal(const std::atomic<bool>* fall) { operator_fall_ = fall; }
  /// Called with every reading, on the supervisor's thread (a GUI forwards it, throttled).
  void setObserver(std::function<void(const RobotReading&, const Morphology& commanded)> observer) {
    observer_ = std::move(observer);
  }
  const CommandGate& gate() const { return gate_; }

 private:
  enum class End { kScored, kFell, kOverheated, kProblem, kUnscored };
  struct Attempt {
    End end{End::kScored};
    std::string reason;
    EvaluationResult result;
  };
  struct Stop {};  // thrown inside an attempt when the emergency stop is pressed

  Attempt attempt(const Candidate& candidate, std::int64_t individual);
  std::optional<Attempt> checkProblems(const RobotReading& reading, std::int64_t individual);

  // The protocol runner's hooks.
  void enter(ProtocolStage stage, WalkDirection direction) override;
  void beforePeriod() override { checkEmergencyStop(); }
  std::array<LegAngles, 4> filter(const std::array<LegAngles, 4>& goals,
                                  int unreachable) override;
  void observe(const RobotReading& reading, const Morphology& commanded) override;
  std::optional<std::string> fallSeen() override;
  std::optional<std::string> problem(const RobotReading& reading) override;
  void beforeFirstWalk() override;
  std::optional<double> measuredDistanceM() override;

  void setStep(SupervisorStep step, const std::string& instruction);
  /// Rests the servos limp until the hottest is at the cooldown target; `why` names the servo
  /// that overheated, its temperature and the limit.
  void cooldown(std::int64_t individual, const std::string& why);
  void recover(const Attempt& problem, std::int64_t individual);
  void torqueOffQuietly();
  void checkEmergencyStop();
  void record(EventKind kind, std::int64_t individual, const std::string& text);

  RobotBackend& robot_;
  const RobotModel& model_;
  Operator& operator_;
  SupervisorOptions options_;
  SupervisorEventSink events_;
  const std::atomic<bool>* emergency_stop_;
  const std::atomic<bool>* operator_fall_{nullptr};
  std::function<void(const RobotReading&, const Morphology&)> observer_;
  CommandGate gate_;
  bool gate_started_{false};
  ProtocolRunner runner_;
  std::optional<Attempt> problem_;  ///< what the problem hook found
  std::string while_;               ///< where in the protocol a fall happens ("while settling")
  SupervisorStep step_{SupervisorStep::kSetLegLengths};
  std::atomic<std::int64_t> current_individual_{0};
  std::string last_voltage_warning_;
  Morphology last_commanded_;  ///< the leg lengths of the last observed reading
};

}  // namespace dyret::hw
