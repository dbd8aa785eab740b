#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/protocol.h"
#include "engine/eval/robot_revision.h"
#include "engine/evo/dyret_genome.h"
#include "engine/evo/nsga2.h"
#include "engine/model/supply_voltage.h"
#include "engine/sim/physics_engine.h"
#include "engine/sim/surface.h"

namespace dyret {

/// What happens when an evaluation does not end `ok`.
struct FailurePolicy {
  enum class Then { kScoreAsWorst, kDiscardAndRedraw, kStopAndAsk };
  int retries{1};  ///< evaluate again up to this many times first
  Then then{Then::kScoreAsWorst};
  bool falls_are_failures{false};  ///< false: a fall is scored as the thesis did (-1, 0)
  bool operator==(const FailurePolicy&) const = default;
};

/// An experiment as its config file describes it (io/experiment_config reads it).
struct ExperimentConfig {
  std::string problem{"dyret"};  ///< dyret, zdt1, zdt2, zdt3, dtlz2
  int genes{0};                  ///< variables of a test problem (0: its usual number)
  /// The robot it evolves on (a config names a revision; the reader sets the genome's controller
  /// rules and ranges from it).
  RobotRevision robot;
  DyretGenome genome;
  std::vector<ObjectiveSpec> objectives;  ///< empty: the problem's defaults
  std::string protocol{"p3"};
  Surface surface;
  double voltage_v{kNominalSupplyV};
  int population{8};
  int generations{8};  ///< including the initial random generation
  bool population_by_complexity{false};
  std::uint64_t seed{1};
  int threads{1};
  VariationConfig variation;
  FailurePolicy policy;
  std::vector<double> reference;  ///< hypervolume reference (objective units); empty: default
  std::optional<bool> order_by_morphology;  ///< empty: when the backend says reconfiguring is slow
  bool keep_samples{false};
  bool sense_terrain{false};  ///< the terrain camera and foot force sensors (P6)
  bool strict_reachability{false};  ///< see EvaluationEnvironment::strict_reachability
  bool deterministic{false};        ///< no evaluation noise (EvaluationNoise): every walk alike
  /// The physics engine every simulated evaluation steps in (config key `physics`).
  PhysicsEngine physics{PhysicsEngine::kBullet};
  /// How Bullet drives the servos (config key `servo_drive`: motor, the default, or torque).
  ServoDrive servo_drive{ServoDrive::kSolverMotor};
  /// The servos' rotor inertia in the joints (config key `servo_rotor_inertia`; SimConfig's).
  bool servo_rotor_inertia{false};
  /// Transferability as a constraint: an evaluation whose walk in the other engine is further
  /// apart than this (relative speed difference) is invalid; 1: no limit.
  double max_engine_disagreement{1.0};
  /// Fitted simulation parameters applied to every evaluation (`evolve --calibration`; the run's
  /// manifest keeps them, so a resume and a re-evaluation walk the same simulated robot).
  std::optional<Calibration> calibration;
  bool operator==(const ExperimentConfig&) const = default;

  bool isTestProblem() const { return problem != "dyret"; }
  /// True when every evaluation also walks in the other physics engine (the engine_disagreement
  /// objective or a max_engine_disagreement below 1).
  bool walksInBothEngines() const;
  /// The objectives, the problem's defaults filled in.
  std::vector<ObjectiveSpec> resolvedObjectives() const;
  /// The reference point, defaults filled in: stability -1, speed 0, cost of transport 1000.
  std::vector<double> resolvedReference() const;
  int resolvedPopulation() const;
  int geneCount() const;
  /// Objective values given to a failure scored as worst (the reference point).
  std::vector<double> worstObjectives() const { return resolvedReference(); }
};

/// Where the experiment's evaluations walk: its surface, voltage, terrain seed (the run's seed),
/// samples kept or not, the reachability rule, the robot revision's servos and control rate, and
/// the calibration when there is one.
EvaluationEnvironment environmentOf(const ExperimentConfig& config);

/// Names of the DyRET objectives: "speed" (m/min, max), "stability" (max),
/// "cost_of_transport" (min).
std::optional<ObjectiveSpec> dyretObjective(const std::string& name);

}  // namespace dyret
