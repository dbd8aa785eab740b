#pragma once

#include <cstdint>
#include <memory>
#include <random>

#include "engine/eval/evaluation.h"
#include "engine/eval/fall_rule.h"
#include "engine/eval/robot_backend.h"
#include "engine/eval/terrain_sensing.h"
#include "engine/gait/candidate.h"
#include "engine/model/robot_model.h"
#include "engine/sim/control_ticks.h"
#include "engine/sim/physics_world.h"
#include "engine/sim/sensor_suite.h"

namespace dyret {

/// The robot of one simulated evaluation: a fresh world with the legs built at the candidate's
/// lengths, standing in its rest pose, stepped one control period per command. It knows the
/// truth, so its tilt comes from the body's pose at every physics step (the body touching the
/// ground too), its distance from the true start, and it stops a period at the step the fall
/// rule fires, where a fall is over.
class SimulationBackend : public RobotBackend {
 public:
  SimulationBackend(const RobotModel& model, const Candidate& candidate,
                    const EvaluationEnvironment& environment, std::uint64_t noise_seed,
                    const FallRule& fall_rule, const EvaluationObserver& observer = {});
  ~SimulationBackend() override;

  /// The joint angles it stands with at the start (the rest pose's inverse kinematics).
  const std::array<LegAngles, 4>& startAngles() const { return start_angles_; }
  std::int64_t physicsSteps() const { return steps_; }
  /// Constraint-solver iterations over all steps so far.
  std::int64_t solverIterations() const { return solver_iterations_; }

  std::string name() const override { return "simulation"; }
  double controlPeriodS() const override;
  void setTorque(bool on) override;
  /// The legs were built at the candidate's lengths; they do not change during an evaluation.
  void commandLegLengths(const Morphology&) override {}
  void commandJoints(const std::array<LegAngles, 4>& goals) override;
  RobotReading read() override;
  void rebootServos() override {}
  bool reconnect() override { return true; }
  bool realTime() const override { return false; }
  std::optional<Eigen::Vector3d> bodyPosition() const override;

 private:
  SimConfig config_;
  FallRule fall_rule_;
  const EvaluationObserver& observer_;
  SensorSuite sensors_;
  std::unique_ptr<PhysicsWorld> world_;
  std::array<LegAngles, 4> start_angles_{};
  std::vector<TiltSample> tilt_;
  EvaluationNoise noise_;
  std::mt19937_64 noise_rng_;  ///< the evaluation noise's own stream
  ControlTicks ticks_;
  std::int64_t steps_{0};
  std::int64_t solver_iterations_{0};
  bool fallen_{false};
  std::optional<SimulatedTerrainSensors> terrain_;  ///< with EvaluationEnvironment::sense_terrain
};

}  // namespace dyret
