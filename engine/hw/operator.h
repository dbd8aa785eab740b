#pragma once

#include <optional>
#include <string>

namespace dyret::hw {

/// After a fall: walk the same individual again, score it as fallen, or discard the attempt.
enum class FallChoice { kRetry, kScoreAsFallen, kDiscard };
/// After a problem that paused the run (lost link, hardware error, stuck actuator): the operator
/// has fixed it and the attempt is made again, or the run stops here (resumable).
enum class ProblemChoice { kResume, kStop };

/// What a person answered to one of the supervisor's questions (a panel's buttons).
struct OperatorAnswer {
  enum class Kind { kReady, kStop, kRetry, kScoreAsFallen, kDiscard, kResume, kDistance };
  Kind kind{Kind::kStop};
  double distance_m{0.0};  ///< with kDistance: the distance measured (m)
};

/// The person watching the robot. The supervisor asks; a terminal, the GUI's supervisor panel or
/// a script answers.
class Operator {
 public:
  virtual ~Operator() = default;
  /// The current step and what the operator should do now (shown, not answered).
  virtual void show(const std::string& step, const std::string& instruction) = 0;
  /// "Robot on the track and ready?" false: stop the run (resumable).
  virtual bool ready(const std::string& what) = 0;
  /// `individual` falls for the `falls`-th time (1, 2, ...) in a row.
  virtual FallChoice afterFall(const std::string& what, int falls) = 0;
  virtual ProblemChoice afterProblem(const std::string& what) = 0;
  /// With no pose source: the distance the operator measured at the end of a walk (m); nullopt
  /// means the walk is not scored.
  virtual std::optional<double> measuredDistanceM(const std::string& what) = 0;
};

}  // namespace dyret::hw
