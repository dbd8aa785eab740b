#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/sim/physics_engine.h"
#include "engine/store/run_store.h"

namespace dyret {

/// One individual walked in the run's engine and in the other one.
struct TransferRow {
  std::int64_t individual{0};
  double speed_run_engine{0.0};    ///< mean of the re-walks in the run's own engine (m/min)
  double speed_other_engine{0.0};  ///< mean of as many re-walks, same seeds, in the other
  double disagreement{0.0};        ///< relative speed difference (EngineAgreement's)
  bool flagged{false};             ///< beyond the tolerance: the gait may exploit its simulator
};

/// Transferability of a run's gaits between the physics engines.
struct TransferCheck {
  PhysicsEngine run_engine{PhysicsEngine::kBullet};
  PhysicsEngine other_engine{PhysicsEngine::kMujoco};
  double tolerance{0.1};
  int times{3};
  std::vector<TransferRow> rows;  ///< in the order walked
  int flagged{0};
  bool stopped{false};  ///< the progress callback asked to stop before every individual was walked
};

/// Called after each individual: its row, how many are done and of how many. Returning false
/// stops the check there (the walks done so far stay in the run).
using TransferProgress =
    std::function<bool(const TransferRow& row, std::size_t done, std::size_t total)>;

/// Walks the front of all evaluations (or every individual) `times` in each engine with the same
/// noise seeds. The walks are stored with the individuals as re-evaluations (their environment
/// names the engine); walks the run already holds are not walked again, so a second check costs
/// nothing and a larger `times` walks only the missing ones.
/// @throws ConfigError when the run is no DyRET run with a speed objective, or the build has no
/// MuJoCo
TransferCheck checkTransfer(RunStore& store, bool every_individual, int times, double tolerance,
                            const TransferProgress& progress = {});

/// What the run already knows of each individual's disagreement between the engines, walking
/// nothing: the walks a transfer check kept (as many in each engine), else the engine_disagreement
/// its evolution measured. Individuals with neither are absent, and so is every individual of a
/// run that walks in no engine or has no speed objective.
std::map<std::int64_t, double> heldDisagreements(const RunStore& store);

}  // namespace dyret
