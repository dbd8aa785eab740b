#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/eval/robot_revision.h"
#include "engine/model/robot_model.h"
#include "engine/sim/physics_engine.h"

namespace dyret {

/// One engine's figures in the engine comparison.
struct EngineBenchmarkRow {
  PhysicsEngine engine{PhysicsEngine::kBullet};
  double evaluation_s_median{0.0};  ///< wall time of one P3 evaluation
  double evaluation_s_min{0.0};
  double steps_per_s_median{0.0};
  double steps_per_s_min{0.0};
  double speed_m_per_min{0.0};       ///< of the P3 walk at the default step
  double fine_speed_m_per_min{0.0};  ///< its own reference: 1/1000 s, 50 solver iterations
  double speed_rel_err{0.0};
  double stability{0.0};
  double fine_stability{0.0};
  double stability_rel_err{0.0};
};

/// Bullet against MuJoCo on the same evaluation (the base gait on the short robot, P3 on lab
/// carpet, 14.8 V), timed in interleaved rounds so a noisy machine slows both alike.
struct EngineBenchmark {
  std::vector<EngineBenchmarkRow> rows;  ///< Bullet first
  int repeats{0};
  /// Bullet's evaluation time / MuJoCo's, per round: how many times faster MuJoCo evaluates.
  double speedup_median{0.0};
  double speedup_min{0.0};
};

/// @param robot the revision walked (the P2 robot: dyret-2018)
/// @param sim the settings both engines walk with (the revision's are applied on top; the
///   engine, step and iterations are the comparison's own)
/// @throws ConfigError when this build has no MuJoCo
EngineBenchmark compareEngineSpeed(const RobotModel& model, const RobotRevision& robot, int repeats,
                                   const std::function<void(const std::string&)>& progress = {},
                                   const SimConfig& sim = {});

}  // namespace dyret
