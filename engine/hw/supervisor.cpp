#include "engine/hw/supervisor.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "engine/core/format.h"
#include "engine/eval/objectives.h"

namespace dyret::hw {

std::string_view stepName(SupervisorStep step) {
  switch (step) {
    case SupervisorStep::kSetLegLengths:
      return "set leg lengths";
    case SupervisorStep::kStartPose:
      return "start pose";
    case SupervisorStep::kWaitReady:
      return "wait for ready";
    case SupervisorStep::kWalk:
      return "walk";
    case SupervisorStep::kScore:
      return "score";
    case SupervisorStep::kPausedAfterFall:
      return "paused: fall";
    case SupervisorStep::kPausedAfterProblem:
      return "paused: problem";
    case SupervisorStep::kCooldown:
      return "cooldown";
  }
  return "?";
}

namespace {

bool lengthsReached(const RobotReading& r, const Morphology& goal, double tolerance_mm) {
  for (std::size_t l = 0; l < 4; ++l) {
    if (std::abs(r.leg_length_mm[l].femur_mm - goal.legs()[l].femur_mm) > tolerance_mm ||
        std::abs(r.leg_length_mm[l].tibia_mm - goal.legs()[l].tibia_mm) > tolerance_mm) {
      return false;
    }
  }
  for (std::uint8_t status : r.actuator_status) {
    if (status == 1)
      return false;
  }
  return true;
}

std::string individualName(std::int64_t id) {
  return "individual " + std::to_string(id);
}

}  // namespace

Supervisor::Supervisor(RobotBackend& robot, const RobotModel& model, Operator& op,
                       SupervisorOptions options, SupervisorEventSink events,
                       const std::atomic<bool>* emergency_stop)
    : robot_(robot),
      model_(model),
      operator_(op),
      options_(std::move(options)),
      events_(std::move(events)),
      emergency_stop_(emergency_stop),
      gate_(model, options_.voltage_v, robot.controlPeriodS()),
      runner_(robot, model, options_.protocol, *this) {}

void Supervisor::record(EventKind kind, std::int64_t individual, const std::string& text) {
  if (events_) {
    events_(kind, individual, text);
  }
}

void Supervisor::setStep(SupervisorStep step, const std::string& instruction) {
  step_ = step;
  operator_.show(std::string(stepName(step)), instruction);
}

void Supervisor::checkEmergencyStop() {
  if (emergency_stop_ != nullptr && emergency_stop_->load()) {
    torqueOffQuietly();
    throw Stop{};
  }
}

void Supervisor::torqueOffQuietly() {
  try {
    robot_.setTorque(false);
  } catch (const Error&) {
    // The link may be what failed; the servos' own watchdog is the last resort then.
  }
}

std::optional<Supervisor::Attempt> Supervisor::checkProblems(const RobotReading& reading,
                                                             std::int64_t individual) {
  if (auto warning = voltageWarning(reading, options_.limits)) {
    if (*warning != last_voltage_warning_) {
      record(EventKind::kVoltageWarning, individual, *warning);
      last_voltage_warning_ = *warning;
    }
  }
  const auto problem = checkReading(reading, options_.limits);
  if (!problem) {
    return std::nullopt;
  }
  Attempt a;
  a.end = problem->kind == GateProblem::Kind::kOverheat ? End::kOverheated : End::kProblem;
  a.reason = problem->reason;
  return a;
}

void Supervisor::enter(ProtocolStage stage, WalkDirection direction) {
  const char* way = direction == WalkDirection::kForward ? "forward" : "back";
  switch (stage) {
    case ProtocolStage::kSettle:
      while_ = "while settling";
      break;
    case ProtocolStage::kStartPose:
      while_ = "while moving to the start pose";
      setStep(SupervisorStep::kStartPose, "moving the legs one at a time to the start pose");
      break;
    case ProtocolStage::kWalk:
      while_ = std::string("while walking ") + way;
      setStep(SupervisorStep::kWalk, std::string("walking ") + way);
      break;
    case ProtocolStage::kScore:
      setStep(SupervisorStep::kScore, "scoring");
      break;
  }
}

std::array<LegAngles, 4> Supervisor::filter(const std::array<LegAngles, 4>& goals,
                                            int unreachable) {
  gate_.holdUnreachable(unreachable);
  return gate_.filter(goals);
}

void Supervisor::observe(const RobotReading& reading, const Morphology& commanded) {
  last_commanded_ = commanded;
  if (observer_) {
    observer_(reading, commanded);
  }
}

std::optional<std::string> Supervisor::fallSeen() {
  if (operator_fall_ != nullptr && operator_fall_->load()) {
    return std::string("the operator saw a fall");
  }
  return std::nullopt;
}

std::optional<std::string> Supervisor::problem(const RobotReading& reading) {
  problem_ = checkProblems(reading, current_individual_);
  if (!problem_) {
    return std::nullopt;
  }
  return problem_->reason;
}

void Supervisor::beforeFirstWalk() {
  const std::int64_t individual = current_individual_;
  setStep(SupervisorStep::kWaitReady, "robot at the start line? press Ready");
  const bool go = operator_.ready(individualName(individual));
  checkEmergencyStop();  // pressed while the question was open
  if (!go) {
    throw SupervisorStopped("the operator stopped the run before " + individualName(individual));
  }
}

std::optional<double> Supervisor::measuredDistanceM() {
  setStep(SupervisorStep::kScore, "measure the distance walked");
  const auto d = operator_.measuredDistanceM(individualName(current_individual_));
  checkEmergencyStop();
  return d;
}

Supervisor::Attempt Supervisor::attempt(const Candidate& candidate, std::int64_t individual) {
  const double period = robot_.controlPeriodS();
  try {
    if (!gate_started_) {
      // First attempt, or after a fall or a pause: the operator has set the robot upright, so
      // torque goes on and the joints are ramped from where they are.
      robot_.setTorque(true);
      gate_.start(robot_.read().joint_angles);
      runner_.setJointAngles(gate_.lastGoals());
      gate_started_ = true;
    }
    // 1. Leg lengths, holding the rest pose meanwhile.
    setStep(SupervisorStep::kSetLegLengths,
            "moving the legs to femur/tibia " +
                formatFixed(candidate.morphology.legs()[0].femur_mm, 1) + "/" +
                formatFixed(candidate.morphology.legs()[0].tibia_mm, 1) + " mm (about 1 mm/s)");
    robot_.commandLegLengths(candidate.morphology);
    const auto rest = ProtocolRunner::restFeet(candidate);
    for (double waited = 0.0;; waited += period) {
      const RobotReading r = runner_.period(candidate.morphology, rest);
      if (auto p = checkProblems(r, individual))
        return *p;
      // Done when the lengths are there and the joints have reached the rest pose.
      if (!gate_.ramping() &&
          lengthsReached(r, candidate.morphology, options_.limits.leg_length_tolerance_mm)) {
        break;
      }
      if (waited > options_.limits.leg_length_timeout_s) {
        return {End::kProblem,
                "leg lengths not reached within " +
                    formatFixed(options_.limits.leg_length_timeout_s, 0) + " s",
                {}};
      }
    }
    // 2. Torque on at the start of the track (the operator has put the robot there); from here
    // the protocol runner walks it: settle, start pose, the operator's go, walk, back, score.
    robot_.setTorque(true);
    gate_.start(robot_.read().joint_angles);
    problem_.reset();
    ProtocolOutcome outcome = runner_.run(candidate);
    switch (outcome.end) {
      case ProtocolOutcome::End::kWalked:
        return {End::kScored, "", std::move(outcome.result)};
      case ProtocolOutcome::End::kFell:
      case ProtocolOutcome::End::kDiverged:
        return {End::kFell, outcome.reason + " " + while_, {}};
      case ProtocolOutcome::End::kProblem:
        return *problem_;
      case ProtocolOutcome::End::kUnmeasured:
        return {End::kUnscored, outcome.reason, {}};
    }
    return {End::kUnscored, outcome.reason, {}};
  } catch (const HardwareError& e) {
    return {End::kProblem, std::string("link lost: ") + e.what(), {}};
  }
}

void Supervisor::cooldown(std::int64_t individual, const std::string& why) {
  const std::string target = formatFixed(options_.limits.cooldown_to_c, 0) + " C";
  setStep(SupervisorStep::kCooldown, why + "; servos resting limp until " + target);
  torqueOffQuietly();
  double hottest = 0.0;
  for (;;) {
    if (emergency_stop_ != nullptr && emergency_stop_->load())
      throw Stop{};
    const RobotReading r = robot_.read();
    if (observer_)
      observer_(r, last_commanded_);  // the panel shows the temperatures fall
    hottest = hottestServoC(r);
    if (hottest <= options_.limits.cooldown_to_c)
      break;
    setStep(SupervisorStep::kCooldown, why + "; servos resting limp until " + target +
                                           ", hottest now " + formatFixed(hottest, 0) + " C");
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.cooldown_poll_s));
  }
  record(EventKind::kCooldown, individual,
         "servos cooled to " + formatFixed(hottest, 0) + " C; torque on again");
}

void Supervisor::recover(const Attempt& problem, std::int64_t individual) {
  if (problem.reason.rfind("link lost", 0) == 0) {
    int tries = 0;
    while (!robot_.reconnect()) {
      if (emergency_stop_ != nullptr && emergency_stop_->load())
        throw Stop{};
      if (++tries % 10 == 0 &&
          operator_.afterProblem("the link is still down after " + std::to_string(tries) +
                                 " tries") == ProblemChoice::kStop) {
        throw SupervisorStopped("the operator stopped the run: link down");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    record(EventKind::kLinkRestored, individual, "every device answers again");
  } else if (problem.reason.find("hardware error") != std::string::npos) {
    robot_.rebootServos();
    record(EventKind::kServosRebooted, individual, "servos rebooted after: " + problem.reason);
  }
  gate_started_ = false;  // the joints may have moved while the run was paused
}

EvaluationResult Supervisor::evaluate(const Candidate& candidate, std::int64_t individual,
                                      int* attempts_made) {
  int falls = 0;
  current_individual_ = individual;
  // Whichever way this ends, nobody is being evaluated afterwards.
  struct Done {
    std::atomic<std::int64_t>& id;
    ~Done() { id = 0; }
  } done{current_individual_};
  try {
    for (int n = 1;; ++n) {
      if (attempts_made != nullptr)
        *attempts_made = n;
      record(EventKind::kAttempt, individual, "attempt " + std::to_string(n) + " started");
      const Attempt a = attempt(candidate, individual);
      if (a.end == End::kScored) {
        record(EventKind::kScored, individual,
               "speed " + formatFixed(a.result.speed_m_per_min, 2) + " m/min, stability " +
                   formatFixed(a.result.stability, 3));
        return a.result;
      }
      EvaluationResult unscored;
      unscored.ended_by = WalkEnd::kFall;
      unscored.stability = kFallenStability;
      if (n >= options_.max_attempts) {
        record(EventKind::kDiscarded, individual, "gave up after " + std::to_string(n) + " attempts");
        unscored.status = EvaluationStatus::kInvalid;
        unscored.reason = "no valid attempt in " + std::to_string(n) + " (last: " + a.reason + ")";
        return unscored;
      }
      switch (a.end) {
        case End::kFell: {
          record(EventKind::kFall, individual, a.reason);
          if (options_.limp_after_fall)
            torqueOffQuietly();
          setStep(SupervisorStep::kPausedAfterFall,
                  "the robot fell: reset it, then Retry, Score as fallen or Discard");
          ++falls;
          const FallChoice choice = operator_.afterFall(a.reason, falls);
          checkEmergencyStop();
          if (choice == FallChoice::kScoreAsFallen) {
            record(EventKind::kScoredFallen, individual, a.reason);
            unscored.status = EvaluationStatus::kFell;
            unscored.reason = a.reason;
            return unscored;
          }
          if (choice == FallChoice::kDiscard) {
            record(EventKind::kDiscarded, individual, "the operator discarded the attempt: " + a.reason);
            unscored.status = EvaluationStatus::kInvalid;
            unscored.reason = "discarded by the operator after: " + a.reason;
            return unscored;
          }
          record(EventKind::kRetry, individual, "the operator reset the robot after the fall");
          gate_started_ = false;
          break;
        }
        case End::kOverheated:
          record(EventKind::kInvalid, individual, "overheated: " + a.reason);
          cooldown(individual, a.reason);
          record(EventKind::kRetry, individual, "evaluated again after the cooldown");
          break;
        case End::kProblem:
        case End::kUnscored: {
          record(EventKind::kPause, individual, a.reason);
          torqueOffQuietly();
          setStep(SupervisorStep::kPausedAfterProblem, a.reason + ": fix it, then Resume");
          const ProblemChoice choice = operator_.afterProblem(a.reason);
          checkEmergencyStop();
          if (choice == ProblemChoice::kStop) {
            throw SupervisorStopped("the operator stopped the run after: " + a.reason);
          }
          recover(a, individual);
          record(EventKind::kRetry, individual, "resumed after: " + a.reason);
          break;
        }
        case End::kScored:
          break;
      }
    }
  } catch (const Stop&) {
    record(EventKind::kEmergencyStop, individual,
           "torque off; the run stops (resume evaluates " + individualName(individual) + " again)");
    throw SupervisorStopped("emergency stop");
  }
}

}  // namespace dyret::hw
