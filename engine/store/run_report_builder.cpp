#include "engine/store/run_report_builder.h"

#include <algorithm>
#include <map>

#include "engine/evo/experiment.h"
#include "engine/store/run_checks.h"
#include "engine/store/run_session.h"

namespace dyret {

RunReport buildRunReport(const RunStore& store) {
  const ExperimentConfig config = runConfig(store);
  RunReport report;
  report.path = store.path().string();
  report.problem = config.problem;
  report.objectives = config.resolvedObjectives();
  report.reference = config.resolvedReference();
  report.generations_planned = config.generations;
  if (!config.isTestProblem()) {
    report.gene_names = config.genome.geneNames();
  }

  // Checked first: a tampered row is refused by name instead of breaking the sums below.
  const StoredRun stored = readCheckedRun(store, config);
  std::map<std::int64_t, StoredIndividual> individuals;
  for (auto& ind : stored.individuals) {
    individuals[ind.id] = ind;
  }
  std::map<std::int64_t, std::vector<double>> told;
  for (const StoredEvaluation& e : stored.evaluations) {
    if (e.kind != EvaluationKind::kEvolution) {
      continue;
    }
    if (e.disposition == Disposition::kRetry) {
      ++report.retries;
    } else if (e.disposition == Disposition::kDiscarded) {
      ++report.discarded;
    } else {
      const bool worst = e.disposition == Disposition::kScoredWorst;
      report.scored_worst += worst ? 1 : 0;
      const auto objectives = worst ? config.worstObjectives() : e.objectives;
      told[e.individual_id] = objectives;
      const auto& ind = individuals[e.individual_id];
      report.evaluations.push_back({e.individual_id, ind.generation, objectives, ind.genes});
    }
  }
  for (const StoredGeneration& g : stored.generations) {
    ReportGeneration generation{g.index, g.evaluations, g.hypervolume, {}};
    for (std::int64_t id : g.population) {
      const auto& ind = individuals[id];
      generation.population.push_back({id, ind.generation, told[id], ind.genes});
    }
    report.generations.push_back(std::move(generation));
  }
  report.finished = static_cast<int>(report.generations.size()) >= config.generations;
  // In individual order, not the order evaluations finished (which depends on the threads and on
  // where a run was stopped): the same run reports the same front and best, bit for bit.
  std::stable_sort(report.evaluations.begin(), report.evaluations.end(),
                   [](const ReportIndividual& a, const ReportIndividual& b) { return a.id < b.id; });

  // The archive's front and its hypervolume.
  std::vector<std::vector<double>> points;
  for (const auto& e : report.evaluations) {
    points.push_back(toMaximised(e.objectives, report.objectives));
  }
  if (!points.empty()) {
    const auto fronts = nonDominatedFronts(points);
    for (int i : fronts[0]) {
      report.front.push_back(report.evaluations[i]);
    }
  }
  report.final_hypervolume = hypervolume(points, toMaximised(report.reference, report.objectives));
  for (std::size_t k = 0; k < report.objectives.size(); ++k) {
    const auto better = [&](const ReportIndividual& a, const ReportIndividual& b) {
      return report.objectives[k].maximise ? a.objectives[k] < b.objectives[k]
                                           : a.objectives[k] > b.objectives[k];
    };
    if (!report.evaluations.empty()) {
      report.best.push_back(
          *std::max_element(report.evaluations.begin(), report.evaluations.end(), better));
    }
  }
  return report;
}

}  // namespace dyret
