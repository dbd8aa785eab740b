#pragma once

#include <cstdint>
#include <vector>

#include "engine/evo/experiment.h"
#include "engine/evo/nsga2.h"
#include "engine/store/run_store.h"

namespace dyret {

/// What a run file holds, read once and checked against the run's config.
struct StoredRun {
  std::vector<StoredIndividual> individuals;
  std::vector<StoredEvaluation> evaluations;
  std::vector<StoredGeneration> generations;
  std::int64_t told{0};  ///< evolution evaluations told (or scored as worst)
};

/// Reads the rows and checks them against the config (sizes, ranges, known ids and values), so
/// a tampered file is refused before anything is built on it.
/// @throws StoreError "RUN: table T, row R, field F: ..."
StoredRun readCheckedRun(const RunStore& store, const ExperimentConfig& config);

/// Checks a saved algorithm state (with the evaluations told since replayed) against the config
/// and the rows: the same population, genes and objectives, a generation the config has, an
/// untold member while a generation is pending, as many told evaluations as it implies.
/// @throws StoreError naming the run file, algorithm_state and the field
void checkSavedState(const RunStore& store, const ExperimentConfig& config,
                     const Nsga2State& state, const StoredRun& run);

}  // namespace dyret
