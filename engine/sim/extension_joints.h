#pragma once

#include <algorithm>

#include "engine/sim/sim_config.h"

namespace dyret {

/// The solver iterations a world needs when its leg extensions move (SimConfig's
/// extensions_as_joints): each tibia's sliding tube and foot weigh 62 g under a 5 kg robot, and
/// the iterative solver carries an extension motor's force through so light a link only with
/// more iterations. At the default 10 a loaded tibia extension stops up to 0.9 mm short.
inline constexpr int kSolverIterationsForExtensionJoints = 30;

/// `config` for a world whose extensions are joints driven by their actuators (the live
/// simulation, the emulated robot).
inline SimConfig withExtensionJoints(SimConfig config) {
  config.extensions_as_joints = true;
  config.solver_iterations =
      std::max(config.solver_iterations, kSolverIterationsForExtensionJoints);
  return config;
}

}  // namespace dyret
