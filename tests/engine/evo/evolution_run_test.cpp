// The evolution loop with a backend and a recorder of its own: what it records per evaluation,
// the failure policy, stopping, and independence from the order evaluations come back in.
#include "engine/evo/evolution_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <set>

#include "engine/evo/test_problems.h"

namespace dyret {
namespace {

/// ZDT1 on the genes, reported in the order asked or reversed; fails the listed individuals'
/// first attempts.
class FakeBackend : public EvaluationBackend {
 public:
  std::string name() const override { return "fake"; }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override {
    std::vector<std::size_t> order(requests.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      order[i] = reversed ? order.size() - 1 - i : i;
    }
    for (std::size_t i : order) {
      ++evaluations;
      EvaluationOutcome outcome;
      outcome.objectives = zdt.evaluate(requests[i].genes);
      if (failing.count(requests[i].individual_id) != 0 && requests[i].attempt == 1) {
        outcome.status = EvaluationStatus::kInvalid;
        outcome.reason = "unreachable";
      }
      if (!done(i, outcome)) {
        return;
      }
    }
  }
  TestProblem zdt = *TestProblem::named("zdt1", 4);
  bool reversed{false};
  std::set<std::int64_t> failing;
  int evaluations{0};
};

/// Keeps every step in memory.
struct MemoryRecorder : RunRecorder {
  struct Step {
    std::int64_t id;
    int attempt;
    Disposition disposition;
    int state_generation;
    std::vector<std::int64_t> created;
    std::optional<CompletedGeneration> completed;
    std::vector<std::string> events;
  };
  void recordStep(const RunStep& step) override {
    Step s{step.individual.id, step.request.attempt, step.disposition, step.state.generation, {},
           step.completed, {}};
    for (const Individual& ind : step.created) {
      s.created.push_back(ind.id);
    }
    for (const RunEvent& e : step.events) {
      s.events.push_back(std::string(eventKindName(e.kind)));
    }
    steps.push_back(s);
  }
  void recordEvent(EventKind kind, std::int64_t, const std::string&) override {
    events.push_back(std::string(eventKindName(kind)));
  }
  std::vector<Step> steps;
  std::vector<std::string> events;
};

ExperimentConfig zdtConfig(const std::string& then = "worst") {
  ExperimentConfig config;
  config.problem = "zdt1";
  config.genes = 4;
  config.population = 6;
  config.generations = 3;
  config.seed = 11;
  config.reference = {11.0, 11.0};
  config.policy.retries = 0;
  config.policy.then = then == "discard" ? FailurePolicy::Then::kDiscardAndRedraw
                                         : FailurePolicy::Then::kScoreAsWorst;
  return config;
}

Nsga2 nsgaFor(const ExperimentConfig& config) {
  return Nsga2(Nsga2Config{config.resolvedPopulation(), config.variation}, config.geneCount(),
               config.resolvedObjectives(), config.seed);
}

/// The steps of a whole run of `config` whose individual `failing`'s first attempt fails.
std::vector<MemoryRecorder::Step> stepsOfARun(const ExperimentConfig& config, std::int64_t failing) {
  FakeBackend backend;
  backend.failing = {failing};
  MemoryRecorder recorder;
  EvolutionRun run(config, nsgaFor(config), backend, recorder);
  run.run();
  return recorder.steps;
}

TEST(EvolutionRun, RecordsEachEvaluationWithWhatItChanged) {
  const ExperimentConfig config = zdtConfig();
  FakeBackend backend;
  MemoryRecorder recorder;
  EvolutionRun run(config, nsgaFor(config), backend, recorder);
  run.run();
  EXPECT_TRUE(run.finished());
  ASSERT_EQ(recorder.steps.size(), 18U);
  int completed = 0;
  for (std::size_t i = 0; i < recorder.steps.size(); ++i) {
    const auto& step = recorder.steps[i];
    const bool last_of_generation = (i + 1) % 6 == 0;
    EXPECT_EQ(step.completed.has_value(), last_of_generation) << i;
    if (step.completed) {
      EXPECT_EQ(step.completed->index, completed);
      EXPECT_EQ(step.completed->evaluations, static_cast<std::int64_t>(i + 1));
      EXPECT_EQ(step.completed->population.size(), 6U);
      ++completed;
      // The next generation's individuals come with the step that made them (none after the last).
      EXPECT_EQ(step.created.size(), completed < 3 ? 6U : 0U) << i;
    } else {
      EXPECT_TRUE(step.created.empty()) << i;
    }
    EXPECT_EQ(step.state_generation, static_cast<int>((i + 1) / 6));
  }
  // Hypervolumes never fall.
  double previous = 0.0;
  for (const auto& step : recorder.steps) {
    if (step.completed) {
      EXPECT_GE(step.completed->hypervolume, previous);
      previous = step.completed->hypervolume;
    }
  }
}

TEST(EvolutionRun, TheOrderOfReportsDoesNotChangeTheRun) {
  const ExperimentConfig config = zdtConfig();
  FakeBackend forward;
  FakeBackend backward;
  backward.reversed = true;
  MemoryRecorder a;
  MemoryRecorder b;
  EvolutionRun run_a(config, nsgaFor(config), forward, a);
  EvolutionRun run_b(config, nsgaFor(config), backward, b);
  run_a.run();
  run_b.run();
  EXPECT_EQ(run_a.nsga().population(), run_b.nsga().population());
  EXPECT_EQ(run_a.archiveHypervolume(), run_b.archiveHypervolume());
}

TEST(EvolutionRun, FailedEvaluationsFollowThePolicy) {
  {
    // Retried once, then told.
    ExperimentConfig config = zdtConfig();
    config.policy.retries = 1;
    const auto steps = stepsOfARun(config, 2);
    ASSERT_EQ(steps.size(), 19U);
    const auto retry = std::find_if(steps.begin(), steps.end(),
                                    [](const auto& s) { return s.id == 2 && s.attempt == 1; });
    ASSERT_NE(retry, steps.end());
    EXPECT_EQ(retry->disposition, Disposition::kRetry);
    EXPECT_EQ(retry->events, std::vector<std::string>{"retry"});
  }
  {
    // Scored as the reference.
    const auto steps = stepsOfARun(zdtConfig("worst"), 3);
    EXPECT_EQ(steps.size(), 18U);
    EXPECT_EQ(steps[2].disposition, Disposition::kScoredWorst);
  }
  {
    // Discarded: a new individual is drawn in its place, with the same step.
    const auto steps = stepsOfARun(zdtConfig("discard"), 4);
    ASSERT_EQ(steps.size(), 19U);
    EXPECT_EQ(steps[3].disposition, Disposition::kDiscarded);
    ASSERT_EQ(steps[3].created.size(), 1U);
    const std::int64_t fresh = steps[3].created[0];
    EXPECT_TRUE(std::any_of(steps.begin(), steps.end(),
                            [fresh](const auto& s) { return s.id == fresh; }));
  }
}

TEST(EvolutionRun, AStopStartsNoFurtherEvaluation) {
  const ExperimentConfig config = zdtConfig();
  FakeBackend backend;
  MemoryRecorder recorder;
  EvolutionRun run(config, nsgaFor(config), backend, recorder);
  std::atomic<bool> stop{false};
  run.run(&stop, [&](const RunProgress& p) {
    if (p.evaluations == 2) {
      stop = true;
    }
  });
  EXPECT_EQ(backend.evaluations, 2);
  EXPECT_EQ(recorder.steps.size(), 2U);
  EXPECT_FALSE(run.finished());
}

}  // namespace
}  // namespace dyret
