#pragma once

#include <cstdint>
#include <functional>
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
};

/// Walks the front of all evaluations (or every individual) `times` in each engine with the same
/// noise seeds. The walks are stored with the individuals as re-evaluations (their environment
/// names the engine); walks the run already holds are not walked again, so a second check costs
/// nothing and a larger `times` walks only the missing ones.
/// @throws ConfigError when the run is no DyRET run with a speed objective, or the build has no
/// MuJoCo
TransferCheck checkTransfer(RunStore& store, bool every_individual, int times, double tolerance,
                            const std::function<void(const TransferRow&)>& progress = {});

}  // namespace dyret
