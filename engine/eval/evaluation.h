#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/eval/terrain_reading.h"
#include "engine/eval/protocol.h"
#include "engine/gait/candidate.h"
#include "engine/gait/gait_params.h"
#include "engine/gait/ground_height.h"
#include "engine/gait/leg_phases.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"
#include "engine/model/supply_voltage.h"
#include "engine/sim/course.h"
#include "engine/sim/sim_config.h"
#include "engine/sim/surface.h"

namespace dyret {

class PhysicsWorld;
class SensorSuite;

/// What differs between two walks of the same gait on the robot, drawn per evaluation from its
/// noise seed (its own stream: the IMU's noise is separate). Off by default in the library;
/// evolution, re-evaluation and `evaluate` turn it on unless asked to be deterministic.
struct EvaluationNoise {
  bool enabled{false};
  double friction_rel_sd{0.05};       ///< the surface's friction times (1 + sd N(0, 1))
  double stiffness_rel_sd{0.10};      ///< the contact stiffness likewise (carpet is not uniform)
  double start_yaw_sd_rad{0.02};      ///< the heading the operator sets the robot down with
  double start_position_sd_m{0.005};  ///< and its place on the start line
  double servo_position_sd_rad{0.002};  ///< on every joint goal, each control period
  bool operator==(const EvaluationNoise&) const = default;
};

/// Where it is evaluated.
struct EvaluationEnvironment {
  Surface surface;
  double voltage_v{kNominalSupplyV};
  std::uint64_t terrain_seed{1};  ///< the rough ground's bumps (the noise seed is separate)
  SimConfig sim;
  /// Keep the raw sensor samples of the walks in the result (run stores can save them).
  bool keep_samples{false};
  /// A gait with a foot target out of reach anywhere is invalid and not walked (the project's
  /// old rule). Off: as the robot's controller, a control period whose pose is out of reach is
  /// skipped (the servos keep their goals) and the walk goes on; skips are counted.
  bool strict_reachability{false};
  EvaluationNoise noise;
  /// The terrain camera and the foot force sensors: each walk reports roughness and hardness.
  bool sense_terrain{false};
  /// A course to walk on instead of `surface` (its bumps from `terrain_seed`), and where on it
  /// the walk starts (m along the course): the robot starts on that spot, facing along it.
  std::shared_ptr<const Course> course;
  double course_start_m{0.0};
};

/// One raw sensor sample of a walk (IMU at 100 Hz with the motion-capture position).
struct SensorSample {
  float time_s;
  float roll_rad, pitch_rad, yaw_rad;
  float acceleration_m_per_s2[3];
  float angular_velocity_rad_per_s[3];
  float position_m[3];
};

enum class EvaluationStatus { kOk, kFell, kInvalid };
enum class WalkEnd { kDistance, kTimeout, kFall };

std::string_view statusName(EvaluationStatus status);
std::string_view walkEndName(WalkEnd end);

/// One walk of an evaluation (forward, or back in reverse).
struct WalkMeasurement {
  WalkDirection direction{WalkDirection::kForward};
  WalkEnd ended_by{WalkEnd::kTimeout};
  double distance_m{0.0};
  double duration_s{0.0};
  double speed_m_per_min{0.0};
  double stability{0.0};
  double energy_j{0.0};
  double max_tilt_rad{0.0};
  int imu_samples{0};
  std::optional<TerrainSummary> terrain;  ///< when the robot sensed the terrain
};

/// The outcome of an evaluation: always a result, never an exception or a NaN.
struct EvaluationResult {
  EvaluationStatus status{EvaluationStatus::kOk};
  std::string reason;  ///< why it is invalid or how it fell
  WalkEnd ended_by{WalkEnd::kTimeout};
  double speed_m_per_min{0.0};              ///< mean over the walks; 0 when fallen
  double stability{0.0};                    ///< mean over the walks; -1 when fallen
  std::optional<double> cost_of_transport;  ///< E / (m g d) over all walks; none when not moved
  double distance_m{0.0};
  double duration_s{0.0};
  double energy_j{0.0};
  double max_tilt_rad{0.0};
  std::int64_t sim_steps{0};
  std::int64_t solver_iterations{0};  ///< over all steps (a measure of the physics' work)
  /// How far the other physics engine's walk of the same gait and seed was (EngineAgreement's
  /// disagreement), when the evaluation walked in both.
  std::optional<double> engine_disagreement;
  /// Control periods whose pose was not sent: a foot target out of reach (the robot's
  /// controller skips such a period and walks on).
  int skipped_periods{0};
  /// The walks' terrain features (their means over the walks that sensed the terrain).
  std::optional<double> terrain_roughness_mse_mm2;
  std::optional<double> terrain_hardness;
  double wall_s{0.0};
  std::vector<WalkMeasurement> walks;
  std::vector<SensorSample> samples;  ///< only with EvaluationEnvironment::keep_samples
};

/// Watches an evaluation (the 3D view replaying an individual); called every control tick.
using EvaluationObserver = std::function<void(const PhysicsWorld&, const SensorSuite&)>;
/// Told when the evaluation enters a stage of its protocol (before that stage's first tick).
using EvaluationStageObserver = std::function<void(ProtocolStage, WalkDirection)>;

/// Evaluates a candidate in a fresh simulated world (a SimulationBackend walked by the
/// ProtocolRunner): stand, settle, move the legs one at a time to the start pose, walk (and walk
/// back where the protocol says), score. The result depends only on the arguments, bit for bit,
/// whatever the thread.
EvaluationResult evaluateInSimulation(const RobotModel& model, const Candidate& candidate,
                                      const EvaluationProtocol& protocol,
                                      const EvaluationEnvironment& environment,
                                      std::uint64_t noise_seed,
                                      const EvaluationObserver& observer = {},
                                      const EvaluationStageObserver& stage_observer = {});

}  // namespace dyret
