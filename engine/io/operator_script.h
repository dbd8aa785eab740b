#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/hw/operator.h"

namespace dyret::hw {

/// Answers the supervisor's prompts from a file, so runs on the emulator need nobody:
///
///     format: dyret-operator/1
///     ready: [auto]                 # auto | stop, one per prompt; the last repeats
///     after_fall: [retry, fallen]   # retry | fallen | discard: the n-th answer for the n-th
///                                   # fall of the same individual (the last repeats)
///     after_problem: [resume]       # resume | stop
///     distance_m: [1.0]             # measured distances, when there is no pose stream
///
/// Omitted keys take the values shown. Every prompt and answer goes to transcript(); the answers
/// after falls and problems are also shown.
class ScriptedOperator : public Operator {
 public:
  /// @throws ConfigError "<file>:<line>: <key>: <reason>"
  static ScriptedOperator parse(const std::string& text, const std::string& source);
  static ScriptedOperator load(const std::filesystem::path& path);

  void show(const std::string& step, const std::string& instruction) override;
  bool ready(const std::string& what) override;
  FallChoice afterFall(const std::string& what, int falls) override;
  ProblemChoice afterProblem(const std::string& what) override;
  std::optional<double> measuredDistanceM(const std::string& what) override;

  /// Every prompt and its answer, in order ("after_fall: retry").
  const std::vector<std::string>& transcript() const { return transcript_; }
  /// Where show() lines go (stderr by default; tests silence it).
  void setEcho(bool echo) { echo_ = echo; }

 private:
  template <typename T>
  static const T& take(std::vector<T>& answers, std::size_t& next);

  std::vector<std::string> ready_{"auto"};
  std::vector<FallChoice> after_fall_{FallChoice::kRetry, FallChoice::kScoreAsFallen};
  std::vector<ProblemChoice> after_problem_{ProblemChoice::kResume};
  std::vector<double> distance_m_{};
  std::size_t next_ready_{0}, next_problem_{0}, next_distance_{0};
  std::vector<std::string> transcript_;
  bool echo_{true};
};

}  // namespace dyret::hw
