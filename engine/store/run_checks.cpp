#include "engine/store/run_checks.h"

#include <cmath>
#include <set>
#include <string>

#include "engine/evo/random.h"

namespace dyret {

namespace {

std::string rowOf(const char* table, std::int64_t row, const char* field) {
  return std::string("table ") + table + ", row " + std::to_string(row) + ", field " + field +
         ": ";
}

bool genesValid(const std::vector<double>& genes, int count) {
  if (static_cast<int>(genes.size()) != count) {
    return false;
  }
  for (double g : genes) {
    if (!(g >= 0.0 && g <= 1.0)) {
      return false;
    }
  }
  return true;
}

bool objectivesValid(const std::vector<double>& objectives, std::size_t count) {
  if (objectives.size() != count) {
    return false;
  }
  for (double v : objectives) {
    if (!std::isfinite(v)) {
      return false;
    }
  }
  return true;
}

}  // namespace

StoredRun readCheckedRun(const RunStore& store, const ExperimentConfig& config) {
  StoredRun run;
  run.individuals = store.individuals();
  run.evaluations = store.evaluations();
  run.generations = store.generations();
  const int genes = config.geneCount();
  const std::size_t objectives = config.resolvedObjectives().size();
  const int population = config.resolvedPopulation();
  std::set<std::int64_t> ids;
  for (const StoredIndividual& ind : run.individuals) {
    if (ind.id <= 0) {
      store.fail(rowOf("individuals", ind.id, "id") + "not a positive id");
    }
    if (ind.generation < 0 || ind.generation > config.generations) {
      store.fail(rowOf("individuals", ind.id, "generation") + std::to_string(ind.generation) +
                 " is outside the config's 0.." + std::to_string(config.generations));
    }
    if (!genesValid(ind.genes, genes)) {
      store.fail(rowOf("individuals", ind.id, "genes") + "needs " + std::to_string(genes) +
                 " genes in [0, 1] (has " + std::to_string(ind.genes.size()) + ")");
    }
    ids.insert(ind.id);
  }
  for (const StoredEvaluation& e : run.evaluations) {
    if (e.kind == EvaluationKind::kReevaluation) {
      continue;
    }
    if (ids.count(e.individual_id) == 0) {
      store.fail(rowOf("evaluations", e.id, "individual_id") + "no individual " +
                 std::to_string(e.individual_id));
    }
    if (e.attempt < 1) {
      store.fail(rowOf("evaluations", e.id, "attempt") + "must be at least 1");
    }
    if (e.disposition == Disposition::kTold && !objectivesValid(e.objectives, objectives)) {
      store.fail(rowOf("evaluations", e.id, "objectives") + "needs " +
                 std::to_string(objectives) + " finite values (has " +
                 std::to_string(e.objectives.size()) + ")");
    }
    run.told += e.told() ? 1 : 0;
  }
  for (std::size_t k = 0; k < run.generations.size(); ++k) {
    const StoredGeneration& g = run.generations[k];
    if (g.index != static_cast<int>(k) || g.index >= config.generations) {
      store.fail(rowOf("generations", g.index, "idx") + "generations must be 0.." +
                 std::to_string(config.generations - 1) + " in order");
    }
    if (static_cast<int>(g.population.size()) != population) {
      store.fail(rowOf("generations", g.index, "population") + "needs " +
                 std::to_string(population) + " individuals (has " +
                 std::to_string(g.population.size()) + ")");
    }
    for (std::int64_t id : g.population) {
      if (ids.count(id) == 0) {
        store.fail(rowOf("generations", g.index, "population") + "no individual " +
                   std::to_string(id));
      }
    }
    if (g.evaluations != static_cast<std::int64_t>(g.index + 1) * population ||
        !std::isfinite(g.hypervolume)) {
      store.fail(rowOf("generations", g.index, "evaluations") + "a generation of " +
                 std::to_string(population) + " completes at " +
                 std::to_string((g.index + 1) * population) + " told evaluations");
    }
  }
  return run;
}

void checkSavedState(const RunStore& store, const ExperimentConfig& config,
                     const Nsga2State& state, const StoredRun& run) {
  const auto fail = [&store](const std::string& field, const std::string& what) {
    store.fail("table algorithm_state, field state." + field + ": " + what);
  };
  const int population = config.resolvedPopulation();
  if (!(state.config == Nsga2Config{population, config.variation})) {
    fail("config", "saved with another population or variation than the run's config");
  }
  if (state.gene_count != config.geneCount()) {
    fail("gene_count", std::to_string(state.gene_count) + ", the config has " +
                           std::to_string(config.geneCount()) + " genes");
  }
  if (state.objectives != config.resolvedObjectives()) {
    fail("objectives", "not the config's objectives");
  }
  if (state.generation < 0 || state.generation > config.generations) {
    fail("generation", std::to_string(state.generation) + " is outside the config's 0.." +
                           std::to_string(config.generations));
  }
  if (static_cast<int>(state.pending.size()) != population) {
    fail("pending", "needs " + std::to_string(population) + " individuals (has " +
                        std::to_string(state.pending.size()) + ")");
  }
  const int parents = state.generation == 0 ? 0 : population;
  if (static_cast<int>(state.population.size()) != parents) {
    fail("population", "needs " + std::to_string(parents) + " individuals (has " +
                           std::to_string(state.population.size()) + ")");
  }
  if (EvolutionRandom random; !random.restoreState(state.random_state)) {
    fail("random_state", "not a saved random engine");
  }
  std::set<std::int64_t> ids;
  int evaluated = 0;
  const std::size_t objectives = config.resolvedObjectives().size();
  for (const auto* group : {&state.population, &state.pending}) {
    const bool parents_group = group == &state.population;
    for (const Individual& ind : *group) {
      const std::string where = (parents_group ? "population" : "pending") + std::string(" (") +
                                std::to_string(ind.id) + ")";
      if (ind.id <= 0 || ind.id >= state.next_id || !ids.insert(ind.id).second) {
        fail(where, "bad or repeated id (next_id " + std::to_string(state.next_id) + ")");
      }
      if (!genesValid(ind.genes, state.gene_count)) {
        fail(where, "needs " + std::to_string(state.gene_count) + " genes in [0, 1]");
      }
      if ((ind.evaluated || parents_group) && !objectivesValid(ind.objectives, objectives)) {
        fail(where, "needs " + std::to_string(objectives) + " finite objective values");
      }
      evaluated += !parents_group && ind.evaluated ? 1 : 0;
    }
  }
  if (evaluated == population) {
    fail("pending", "every member is told, yet the generation did not advance");
  }
  const std::int64_t implied = static_cast<std::int64_t>(state.generation) * population + evaluated;
  if (run.told != implied) {
    fail("generation", "generation " + std::to_string(state.generation) + " with " +
                           std::to_string(evaluated) + " told members implies " +
                           std::to_string(implied) + " told evaluations; table evaluations has " +
                           std::to_string(run.told));
  }
  // An older version wrote a completed generation in a transaction of its own: only the last
  // one may be missing (resume repairs it).
  if (static_cast<int>(run.generations.size()) < state.generation - 1 ||
      static_cast<int>(run.generations.size()) > state.generation) {
    fail("generation", std::to_string(state.generation) + ", but table generations has " +
                           std::to_string(run.generations.size()) + " rows");
  }
  if (static_cast<int>(run.generations.size()) == state.generation - 1 && evaluated > 0) {
    fail("generation", "generation " + std::to_string(state.generation - 1) +
                           " has no row, yet the next one has told members (nothing to rebuild "
                           "it from)");
  }
}

}  // namespace dyret
