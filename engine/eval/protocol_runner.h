#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "engine/eval/evaluation.h"
#include "engine/eval/fall_rule.h"
#include "engine/eval/protocol.h"
#include "engine/eval/robot_backend.h"
#include "engine/gait/candidate.h"
#include "engine/gait/gait_planner.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// What the runner reports and asks on the way. A simulated evaluation needs none of it; the
/// supervisor puts its safety gates and its operator here.
class ProtocolHooks {
 public:
  virtual ~ProtocolHooks() = default;
  virtual void enter(ProtocolStage /*stage*/, WalkDirection /*direction*/) {}
  /// Called before every control period (the emergency stop throws from here).
  virtual void beforePeriod() {}
  /// The joint goals about to be sent; `unreachable` legs kept their last angles.
  virtual std::array<LegAngles, 4> filter(const std::array<LegAngles, 4>& goals,
                                          int /*unreachable*/) {
    return goals;
  }
  virtual void observe(const RobotReading& /*reading*/, const Morphology& /*commanded*/) {}
  /// A fall someone else saw (the operator's button), checked with the fall rule.
  virtual std::optional<std::string> fallSeen() { return std::nullopt; }
  /// A reason to give up the attempt (a safety gate), checked after every period.
  virtual std::optional<std::string> problem(const RobotReading& /*reading*/) {
    return std::nullopt;
  }
  /// Before the first walk, at the start line: false stops (the hook may throw instead).
  virtual void beforeFirstWalk() {}
  /// Without any pose: the distance someone measured (m); nullopt leaves the walk unscored.
  virtual std::optional<double> measuredDistanceM() { return std::nullopt; }
};

/// How a protocol ended.
struct ProtocolOutcome {
  enum class End {
    kWalked,      ///< every walk ended upright; `result` is scored
    kFell,        ///< `result` is scored as fallen (its walks up to the fall included)
    kDiverged,    ///< the simulation diverged; `result` is invalid
    kProblem,     ///< a hook gave up the attempt; no result
    kUnmeasured,  ///< no pose and no measured distance; no result
  };
  End end{End::kWalked};
  std::string reason;
  EvaluationResult result;
};

/// Walks one candidate through an evaluation protocol on any robot backend, one control period
/// at a time: settle in the rest pose, move the legs one at a time to the start pose, walk (and
/// walk back where the protocol says), score. One fall rule, one measurement, one scoring, for
/// the simulated robot and the real one alike.
class ProtocolRunner {
 public:
  ProtocolRunner(RobotBackend& robot, const RobotModel& model, const EvaluationProtocol& protocol,
                 ProtocolHooks& hooks, bool keep_samples = false);

  /// Where the joints are: the inverse kinematics starts from here.
  void setJointAngles(const std::array<LegAngles, 4>& angles) { ik_angles_ = angles; }
  /// The candidate's rest pose (foot targets).
  static std::array<Eigen::Vector3d, 4> restFeet(const Candidate& candidate);
  /// One control period towards foot targets; returns what the robot read. A period with a
  /// foot target out of reach sends the last pose again (counted), as the robot's controller.
  RobotReading period(const Morphology& morphology, const std::array<Eigen::Vector3d, 4>& feet);
  /// The whole protocol, from the rest pose.
  ProtocolOutcome run(const Candidate& candidate);

 private:
  struct Interruption {
    ProtocolOutcome::End end;
    std::string reason;
  };
  /// The fall rule over the period's tilt, the fall someone saw, then the hooks' problems.
  std::optional<Interruption> check(const RobotReading& reading);
  /// One walk; `interruption` is set when it did not end by distance or time.
  WalkMeasurement walk(const Candidate& candidate, const GaitPlanner& planner,
                       std::optional<Interruption>& interruption);

  RobotBackend& robot_;
  const RobotModel& model_;
  EvaluationProtocol protocol_;
  ProtocolHooks& hooks_;
  bool keep_samples_;
  FallRule fall_rule_;
  std::array<Eigen::Vector3d, 4> feet_{};
  std::array<LegAngles, 4> ik_angles_{};
  int skipped_periods_{0};
  std::optional<double> last_energy_meter_j_;
  bool walking_{false};
  double walk_max_tilt_{0.0};
  std::vector<SensorSample> samples_;
};

}  // namespace dyret
