#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/event_kind.h"
#include "engine/evo/evaluation_backend.h"
#include "engine/evo/experiment.h"
#include "engine/evo/nsga2.h"

namespace dyret {

/// What became of one evaluation.
enum class Disposition { kTold, kRetry, kScoredWorst, kDiscarded };
std::string_view dispositionName(Disposition disposition);
/// The disposition of a name dispositionName() gives; nullopt for any other text.
std::optional<Disposition> dispositionNamed(std::string_view name);
/// The event a disposition other than kTold records (kRetry, kScoredWorst, kDiscarded).
EventKind eventKindOf(Disposition disposition);

/// A generation that an evaluation completed: its survivors and the archive's hypervolume.
struct CompletedGeneration {
  int index{0};
  std::int64_t evaluations{0};  ///< told so far
  double hypervolume{0.0};
  std::vector<std::int64_t> population;
};

struct RunEvent {
  EventKind kind{EventKind::kNote};
  std::int64_t individual_id{0};
  std::string message;
};

/// Everything one evaluation changes in a run, to be written together: a run stopped at any
/// moment holds all of it or none of it.
struct RunStep {
  const Individual& individual;
  const EvaluationRequest& request;
  const EvaluationOutcome& outcome;
  Disposition disposition;
  const Nsga2State& state;                       ///< the algorithm right after it
  std::vector<Individual> created;               ///< a redrawn individual, or the next generation
  std::optional<CompletedGeneration> completed;  ///< the generation it completed, if any
  std::vector<RunEvent> events;                  ///< what the operator should read about it
  /// Other outcomes have already arrived and are recorded next: the recorder may commit this
  /// step together with them (they came in together, so nothing completed waits on a commit).
  bool more_waiting{false};
};

/// Where a run is written as it goes (store/ implements it with SQLite). Each call is one
/// transaction, so a run killed at any moment loses at most the evaluations in flight; steps
/// whose outcomes arrived together (`more_waiting`) may share one, committed with the last.
class RunRecorder {
 public:
  virtual ~RunRecorder() = default;
  virtual void recordStep(const RunStep& step) = 0;
  virtual void recordEvent(EventKind kind, std::int64_t individual_id,
                           const std::string& message) = 0;
  /// Commits steps recorded with `more_waiting` whose followers did not come.
  virtual void flush() {}
};

/// The operator's answer when the policy says "stop and ask".
enum class FailureDecision { kRetry, kScoreAsWorst, kDiscard };
using FailureQuestion = std::function<FailureDecision(const Individual&, const EvaluationOutcome&)>;

struct RunProgress {
  int generation{0};
  int generations{0};
  std::int64_t evaluations{0};  ///< told so far
  std::int64_t evaluations_total{0};
  double hypervolume{0.0};
};

/// The evolution loop: asks NSGA-II for untold candidates, has the backend evaluate them,
/// applies the failure policy, tells, and records everything as it happens.
class EvolutionRun {
 public:
  /// @param told_objectives objective vectors told so far (when resuming)
  /// @param attempts evaluations made so far per individual (when resuming)
  EvolutionRun(ExperimentConfig config, Nsga2 nsga, EvaluationBackend& backend,
               RunRecorder& recorder, std::vector<std::vector<double>> told_objectives = {},
               std::map<std::int64_t, int> attempts = {});

  void setFailureQuestion(FailureQuestion question) { question_ = std::move(question); }
  /// Runs until every generation is evaluated or `stop` becomes true: then no evaluation is
  /// started, those in flight are finished and recorded.
  void run(const std::atomic<bool>* stop = nullptr,
           const std::function<void(const RunProgress&)>& progress = {});

  bool finished() const { return nsga_.generation() >= config_.generations; }
  const Nsga2& nsga() const { return nsga_; }
  /// Hypervolume of the archive of every evaluation told so far.
  double archiveHypervolume() const;
  std::int64_t toldEvaluations() const { return told_count_; }

 private:
  void handle(const EvaluationRequest& request, const EvaluationOutcome& outcome);
  /// The failure policy's verdict on an evaluation (may ask the operator).
  Disposition dispose(const Individual& individual, const EvaluationRequest& request,
                      const EvaluationOutcome& outcome, std::vector<RunEvent>& events);
  /// Adds told objectives to the archive, keeping only its non-dominated points.
  void addToArchive(const std::vector<double>& objectives);
  std::uint64_t noiseSeed(std::int64_t id, int attempt) const;

  ExperimentConfig config_;
  Nsga2 nsga_;
  EvaluationBackend& backend_;
  RunRecorder& recorder_;
  std::vector<std::vector<double>> archive_;  ///< non-dominated told points, maximised
  std::int64_t told_count_{0};
  double hypervolume_{0.0};
  std::map<std::int64_t, int> attempts_;
  FailureQuestion question_;
  std::vector<ObjectiveSpec> specs_;
  std::vector<double> reference_maximised_;
};

}  // namespace dyret
