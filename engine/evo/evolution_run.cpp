#include "engine/evo/evolution_run.h"

#include <algorithm>

#include "engine/core/demand.h"
#include "engine/evo/evaluation_order.h"
#include "engine/evo/objectives_space.h"

namespace dyret {

std::string_view dispositionName(Disposition disposition) {
  switch (disposition) {
    case Disposition::kTold:
      return "told";
    case Disposition::kRetry:
      return "retry";
    case Disposition::kScoredWorst:
      return "scored_worst";
    case Disposition::kDiscarded:
      return "discarded";
  }
  return "told";
}

EventKind eventKindOf(Disposition disposition) {
  switch (disposition) {
    case Disposition::kRetry:
      return EventKind::kRetry;
    case Disposition::kScoredWorst:
      return EventKind::kScoredWorst;
    case Disposition::kDiscarded:
    case Disposition::kTold:
      break;
  }
  return EventKind::kDiscarded;
}

std::optional<Disposition> dispositionNamed(std::string_view name) {
  for (Disposition d : {Disposition::kTold, Disposition::kRetry, Disposition::kScoredWorst,
                        Disposition::kDiscarded}) {
    if (dispositionName(d) == name) {
      return d;
    }
  }
  return std::nullopt;
}

EvolutionRun::EvolutionRun(ExperimentConfig config, Nsga2 nsga, EvaluationBackend& backend,
                           RunRecorder& recorder, std::vector<std::vector<double>> told_objectives,
                           std::map<std::int64_t, int> attempts)
    : config_(std::move(config)),
      nsga_(std::move(nsga)),
      backend_(backend),
      recorder_(recorder),
      attempts_(std::move(attempts)),
      specs_(config_.resolvedObjectives()),
      reference_maximised_(toMaximised(config_.resolvedReference(), specs_)) {
  for (const auto& objectives : told_objectives) {
    addToArchive(objectives);
  }
  hypervolume_ = hypervolume(archive_, reference_maximised_);
}

void EvolutionRun::addToArchive(const std::vector<double>& objectives) {
  ++told_count_;
  const std::vector<double> point = toMaximised(objectives, specs_);
  for (const auto& member : archive_) {
    if (dominates(member, point) || member == point) {
      return;
    }
  }
  std::erase_if(archive_,
                [&point](const std::vector<double>& member) { return dominates(point, member); });
  archive_.push_back(point);
}

double EvolutionRun::archiveHypervolume() const {
  return hypervolume_;
}

std::uint64_t EvolutionRun::noiseSeed(std::int64_t id, int attempt) const {
  // splitmix64 of (seed, id, attempt): independent of order and thread count.
  std::uint64_t z = config_.seed * 0x9e3779b97f4a7c15ULL +
                    static_cast<std::uint64_t>(id) * 0xbf58476d1ce4e5b9ULL +
                    static_cast<std::uint64_t>(attempt) * 0x94d049bb133111ebULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void EvolutionRun::run(const std::atomic<bool>* stop,
                       const std::function<void(const RunProgress&)>& progress) {
  const auto report = [&] {
    if (progress) {
      progress(
          RunProgress{nsga_.generation(), config_.generations, toldEvaluations(),
                      static_cast<std::int64_t>(config_.generations) * config_.resolvedPopulation(),
                      archiveHypervolume()});
    }
  };
  const auto stopping = [stop] { return stop != nullptr && stop->load(); };
  report();
  const bool order = config_.order_by_morphology.value_or(backend_.reconfigurationIsSlow());
  while (!finished() && !stopping()) {
    std::vector<const Individual*> untold;
    for (const Individual& ind : nsga_.pending()) {
      if (!ind.evaluated) {
        untold.push_back(&ind);
      }
    }
    // A pending generation with nothing left to evaluate would have advanced: the state is not
    // one this loop made (resume checks it, so this is a bug).
    DYRET_DEMAND(!untold.empty());
    if (order && !config_.isTestProblem()) {
      std::vector<Morphology> morphologies;
      for (const Individual* ind : untold) {
        morphologies.push_back(config_.genome.decode(ind->genes).morphology);
      }
      const auto visit = morphologyOrder(morphologies, Morphology{}, nsga_.generation() % 2 == 1);
      std::vector<const Individual*> ordered;
      for (int i : visit) {
        ordered.push_back(untold[i]);
      }
      untold = ordered;
    }
    std::vector<EvaluationRequest> requests;
    for (const Individual* ind : untold) {
      const int attempt = attempts_[ind->id] + 1;
      requests.push_back({ind->id, attempt, ind->genes, noiseSeed(ind->id, attempt)});
    }
    backend_.evaluate(requests, [&](std::size_t i, const EvaluationOutcome& outcome) {
      handle(requests[i], outcome);
      report();
      return !stopping();
    });
    recorder_.flush();
  }
}

Disposition EvolutionRun::dispose(const Individual& individual, const EvaluationRequest& request,
                                  const EvaluationOutcome& outcome, std::vector<RunEvent>& events) {
  const bool failed =
      outcome.status == EvaluationStatus::kInvalid ||
      (outcome.status == EvaluationStatus::kFell && config_.policy.falls_are_failures);
  if (!failed) {
    return Disposition::kTold;
  }
  if (request.attempt <= config_.policy.retries) {
    return Disposition::kRetry;
  }
  FailurePolicy::Then then = config_.policy.then;
  if (then == FailurePolicy::Then::kStopAndAsk) {
    if (!question_) {
      events.push_back({EventKind::kNoOperator, individual.id, "nobody to ask: scored as worst"});
      return Disposition::kScoredWorst;
    }
    switch (question_(individual, outcome)) {
      case FailureDecision::kRetry:
        return Disposition::kRetry;
      case FailureDecision::kDiscard:
        return Disposition::kDiscarded;
      case FailureDecision::kScoreAsWorst:
        return Disposition::kScoredWorst;
    }
  }
  return then == FailurePolicy::Then::kDiscardAndRedraw ? Disposition::kDiscarded
                                                        : Disposition::kScoredWorst;
}

void EvolutionRun::handle(const EvaluationRequest& request, const EvaluationOutcome& outcome) {
  const int generation = nsga_.generation();
  const auto it =
      std::find_if(nsga_.pending().begin(), nsga_.pending().end(),
                   [&](const Individual& ind) { return ind.id == request.individual_id; });
  const Individual individual = *it;
  attempts_[request.individual_id] = request.attempt;

  std::vector<RunEvent> events;
  const Disposition disposition = dispose(individual, request, outcome, events);
  std::vector<Individual> created;
  switch (disposition) {
    case Disposition::kTold:
    case Disposition::kScoredWorst: {
      const std::vector<double> told_objectives =
          disposition == Disposition::kTold ? outcome.objectives : config_.worstObjectives();
      nsga_.tell(request.individual_id, told_objectives);
      addToArchive(told_objectives);
      break;
    }
    case Disposition::kDiscarded: {
      const std::int64_t fresh = nsga_.redraw(request.individual_id);
      const auto made = std::find_if(nsga_.pending().begin(), nsga_.pending().end(),
                                     [&](const Individual& ind) { return ind.id == fresh; });
      created.push_back(*made);
      break;
    }
    case Disposition::kRetry:
      break;
  }
  if (disposition != Disposition::kTold) {
    events.push_back({eventKindOf(disposition), individual.id,
                      std::string(statusName(outcome.status)) + ": " + outcome.reason});
  }
  std::optional<CompletedGeneration> completed;
  if (nsga_.generation() > generation) {
    hypervolume_ = hypervolume(archive_, reference_maximised_);
    completed = CompletedGeneration{generation, toldEvaluations(), archiveHypervolume(), {}};
    for (const Individual& ind : nsga_.population()) {
      completed->population.push_back(ind.id);
    }
    if (!finished()) {
      created = nsga_.pending();
    }
  }
  recorder_.recordStep(RunStep{individual, request, outcome, disposition, nsga_.state(),
                               std::move(created), std::move(completed), std::move(events),
                               backend_.moreOutcomesWaiting()});
}

}  // namespace dyret
