#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "engine/eval/evaluation.h"
#include "engine/eval/live_readout.h"
#include "engine/gait/gait_planner.h"
#include "engine/gait/start_pose_adjuster.h"
#include "engine/sim/control_ticks.h"
#include "engine/sim/physics_world.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/sim/sensor_suite.h"

namespace dyret {

/// A live simulation for the workbench's 3D view: one robot walking a gait that can change at
/// any moment (phase-continuous when the frequency changes), leg lengths that move at the
/// actuators' ~1 mm/s, surface and voltage changes, pause, single steps, reset. It owns no
/// thread: whoever drives it calls advance() or stepTick() from one thread.
class Simulation {
 public:
  Simulation(const RobotModel& model, const Candidate& candidate, const Surface& surface,
             const SimConfig& config = {}, std::uint64_t seed = 1);
  ~Simulation();

  void setGait(const GaitParams& gait);
  /// The leg lengths to move to; they change at the actuators' speed.
  void setMorphology(const Morphology& morphology);
  void setGroundRule(const GroundHeightRule& rule);
  /// Rebuilds the world on the new ground, the robot standing where it was.
  void setSurface(const Surface& surface);
  /// Rebuilds the world on a course (its start at the origin, the whole course and 2 m around
  /// it built), the robot standing where it was; nullptr: back to the surface.
  void setCourse(std::shared_ptr<const Course> course);
  void setVoltage(double voltage_v);
  /// Walk the gait, or stand in the rest pose.
  void setWalking(bool walking);
  void setPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }
  /// Simulated seconds per wall second (0.25..8).
  void setSpeedFactor(double factor);
  double speedFactor() const { return speed_factor_; }
  /// Back to standing at the origin in the rest pose.
  void reset();

  /// Runs the control ticks due after `wall_seconds` of real time (none while paused).
  int advance(double wall_seconds);
  /// One control tick (also while paused).
  void stepTick();

  SceneSnapshot snapshot() const;
  LiveReadout readout() const;
  const Candidate& candidate() const { return candidate_; }
  /// Gait periods walked since the walk started (0 while the legs step to the start pose).
  double phase() const { return phase_; }
  double timeS() const;
  double tickS() const;

 private:
  void build(const Eigen::Isometry3d* keep_pose);
  void updatePlanner();
  void startAdjusting(const std::array<Eigen::Vector3d, 4>& goal);

  const RobotModel& model_;
  Candidate candidate_;
  Surface surface_;
  std::shared_ptr<const CourseGround> course_ground_;
  SimConfig config_;
  std::uint64_t seed_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<SensorSuite> sensors_;
  std::unique_ptr<GaitPlanner> planner_;
  std::unique_ptr<StartPoseAdjuster> adjuster_;
  Morphology measured_;
  std::array<LegAngles, 4> angles_{};
  std::array<Eigen::Vector3d, 4> feet_{};
  double phase_{0.0};
  bool walking_{true};
  bool paused_{false};
  double speed_factor_{1.0};
  double pending_s_{0.0};
  ControlTicks ticks_{config_.control_rate_hz, config_.time_step_s};  ///< restarted with each world
  struct WindowSample {
    double time_s;
    Eigen::Vector3d position_m;
    double energy_j;
  };
  std::deque<WindowSample> window_;
  std::deque<ImuSample> imu_window_;
  std::array<std::deque<Eigen::Vector3d>, 4> traces_;
};

}  // namespace dyret
