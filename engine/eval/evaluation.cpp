#include "engine/eval/evaluation.h"

#include <chrono>
#include <cmath>

#include "engine/core/format.h"
#include "engine/eval/objectives.h"
#include "engine/gait/gait_planner.h"
#include "engine/gait/start_pose_adjuster.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/kinematics/robot_ik.h"
#include "engine/sim/imu_model.h"
#include "engine/sim/physics_world.h"
#include "engine/sim/sensor_suite.h"

namespace dyret {

std::string_view statusName(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::kOk:
      return "ok";
    case EvaluationStatus::kFell:
      return "fell";
    case EvaluationStatus::kInvalid:
      return "invalid";
  }
  return "invalid";
}

std::string_view walkEndName(WalkEnd end) {
  switch (end) {
    case WalkEnd::kDistance:
      return "distance";
    case WalkEnd::kTimeout:
      return "timeout";
    case WalkEnd::kFall:
      return "fall";
  }
  return "timeout";
}

void sumWalks(EvaluationResult& result) {
  for (const WalkMeasurement& w : result.walks) {
    result.distance_m += w.distance_m;
    result.duration_s += w.duration_s;
    result.energy_j += w.energy_j;
    result.max_tilt_rad = std::max(result.max_tilt_rad, w.max_tilt_rad);
  }
}

void scoreUprightWalks(EvaluationResult& result, double mass_kg) {
  result.status = EvaluationStatus::kOk;
  result.ended_by = WalkEnd::kDistance;
  double speed = 0.0;
  double stability = 0.0;
  for (const WalkMeasurement& w : result.walks) {
    speed += w.speed_m_per_min;
    stability += w.stability;
    if (w.ended_by == WalkEnd::kTimeout) {
      result.ended_by = WalkEnd::kTimeout;
    }
  }
  const double n = static_cast<double>(std::max<std::size_t>(result.walks.size(), 1));
  result.speed_m_per_min = speed / n;
  result.stability = stability / n;
  result.cost_of_transport = costOfTransport(result.energy_j, mass_kg, result.distance_m);
}

namespace {

/// Runs the control loop of one evaluation: foot targets every control tick, physics steps in
/// between, sensors after every step, fall detection.
class EvaluationRun {
 public:
  EvaluationRun(const RobotModel& model, const Candidate& candidate,
                const EvaluationProtocol& protocol, const EvaluationEnvironment& environment,
                std::uint64_t noise_seed, const EvaluationObserver& observer)
      : model_(model),
        candidate_(candidate),
        protocol_(protocol),
        observer_(observer),
        keep_samples_(environment.keep_samples),
        config_(withVoltage(environment.sim, environment.voltage_v)),
        rest_planner_(candidate.gait, candidate.morphology, candidate.ground),
        sensors_(config_, noise_seed) {
    for (Leg leg : kAllLegs) {
      feet_[legIndex(leg)] = rest_planner_.restTarget(leg);
    }
    solveRobotIk(model_, candidate_.morphology, feet_, angles_);
    const double clearance = 0.002 + 3.0 * environment.surface.roughness_rms_m;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation().z() = standingBaseHeightM(model_, candidate_.morphology, angles_, clearance);
    world_ = std::make_unique<PhysicsWorld>(model_, candidate_.morphology, environment.surface,
                                            environment.terrain_seed, config_, base, angles_);
    steps_per_tick_ = std::max(
        1, static_cast<int>(std::lround(1.0 / (config_.control_rate_hz * config_.time_step_s))));
  }

  EvaluationResult run() {
    EvaluationResult result;
    // Settle in the rest pose.
    const int settle_ticks =
        static_cast<int>(std::lround(protocol_.settle_s * config_.control_rate_hz));
    for (int t = 0; t < settle_ticks && !fell_; ++t) {
      tick();
    }
    std::vector<WalkDirection> directions = {WalkDirection::kForward};
    if (protocol_.walk_back) {
      directions.push_back(WalkDirection::kReverse);
    }
    for (WalkDirection direction : directions) {
      if (fell_) {
        break;
      }
      const GaitPlanner planner(candidate_.gait, candidate_.morphology, candidate_.ground,
                                direction);
      moveToStartPose(planner);
      if (fell_) {
        break;
      }
      result.walks.push_back(walk(planner));
    }
    finish(result);
    return result;
  }

  std::int64_t steps() const { return steps_; }

 private:
  static SimConfig withVoltage(SimConfig config, double voltage_v) {
    config.voltage_v = voltage_v;
    return config;
  }

  /// Sends the current foot targets and runs one control period of physics.
  void tick() {
    solveRobotIk(model_, candidate_.morphology, feet_, angles_);
    world_->setJointTargets(angles_);
    for (int s = 0; s < steps_per_tick_ && !fell_; ++s) {
      world_->step();
      ++steps_;
      sensors_.update(world_->state());
      checkFall();
    }
    if (observer_) {
      observer_(*world_, sensors_);
    }
  }

  void checkFall() {
    const PhysicsState& state = world_->state();
    if (!state.base_pose.matrix().allFinite()) {
      fell_ = true;
      diverged_ = true;
      return;
    }
    const double tilt = tiltOf(state.base_pose.linear());
    if (recording_) {
      max_tilt_ = std::max(max_tilt_, tilt);
    }
    if (tilt > protocol_.fall_tilt_rad) {
      fell_ = true;
      fall_reason_ = "tilted " + formatFixed(tilt, 2) + " rad (limit " +
                     formatFixed(protocol_.fall_tilt_rad, 2) +
                     ") at t = " + formatFixed(state.time_s, 2) + " s";
    } else if (state.body_on_ground) {
      fell_ = true;
      fall_reason_ = "body touched the ground at t = " + formatFixed(state.time_s, 2) + " s";
    }
  }

  void moveToStartPose(const GaitPlanner& planner) {
    StartPoseAdjuster adjuster(feet_, planner.footTargets(0.0));
    std::array<Eigen::Vector3d, 4> targets;
    while (!fell_ && adjuster.next(targets)) {
      feet_ = targets;
      tick();
    }
  }

  WalkMeasurement walk(const GaitPlanner& planner) {
    WalkMeasurement m;
    m.direction = planner.direction();
    sensors_.clearRecording();
    sensors_.setRecording(true);
    recording_ = true;
    max_tilt_ = 0.0;
    const Eigen::Vector3d start = world_->state().base_pose.translation();
    const double energy_start = sensors_.energyJ();
    const double tick_s = steps_per_tick_ * config_.time_step_s;
    double phase = 0.0;
    double elapsed = 0.0;
    const double forward_sign = planner.direction() == WalkDirection::kForward ? 1.0 : -1.0;
    m.ended_by = WalkEnd::kTimeout;
    while (!fell_) {
      feet_ = planner.footTargets(phase);
      tick();
      phase += planner.frequencyHz() * tick_s;
      elapsed += tick_s;
      const Eigen::Vector3d moved = sensors_.lastMocap().position_m - start;
      m.distance_m =
          protocol_.forward_axis_only ? forward_sign * moved.y() : std::hypot(moved.x(), moved.y());
      if (m.distance_m >= protocol_.distance_m) {
        m.ended_by = WalkEnd::kDistance;
        break;
      }
      if (elapsed >= protocol_.timeout_s - 1e-9) {
        break;
      }
    }
    recording_ = false;
    sensors_.setRecording(false);
    if (keep_samples_) {
      const auto& imu = sensors_.imuSamples();
      const auto& mocap = sensors_.mocapSamples();
      for (std::size_t i = 0; i < imu.size(); ++i) {
        const ImuSample& s = imu[i];
        const Eigen::Vector3d p = i < mocap.size() ? mocap[i].position_m : Eigen::Vector3d::Zero();
        samples_.push_back(SensorSample{
            float(s.time_s),
            float(s.attitude.roll_rad),
            float(s.attitude.pitch_rad),
            float(s.attitude.yaw_rad),
            {float(s.linear_acceleration_m_per_s2.x()), float(s.linear_acceleration_m_per_s2.y()),
             float(s.linear_acceleration_m_per_s2.z())},
            {float(s.angular_velocity_rad_per_s.x()), float(s.angular_velocity_rad_per_s.y()),
             float(s.angular_velocity_rad_per_s.z())},
            {float(p.x()), float(p.y()), float(p.z())}});
      }
    }
    m.duration_s = elapsed;
    m.energy_j = sensors_.energyJ() - energy_start;
    m.max_tilt_rad = max_tilt_;
    m.imu_samples = static_cast<int>(sensors_.imuSamples().size());
    if (fell_) {
      m.ended_by = WalkEnd::kFall;
      m.stability = kFallenStability;
      m.speed_m_per_min = 0.0;
    } else {
      m.stability = stabilityObjective(sensors_.imuSamples());
      m.speed_m_per_min = speedMPerMin(m.distance_m, m.duration_s);
    }
    return m;
  }

  void finish(EvaluationResult& result) {
    result.sim_steps = steps_;
    result.samples = std::move(samples_);
    sumWalks(result);
    if (diverged_) {
      result = EvaluationResult{};
      result.status = EvaluationStatus::kInvalid;
      result.reason = "the simulation diverged";
      result.ended_by = WalkEnd::kFall;
      result.stability = kFallenStability;
      result.sim_steps = steps_;
      return;
    }
    if (fell_) {
      result.status = EvaluationStatus::kFell;
      result.reason = fall_reason_;
      result.ended_by = WalkEnd::kFall;
      result.stability = kFallenStability;
      result.speed_m_per_min = 0.0;
      result.cost_of_transport.reset();
      return;
    }
    scoreUprightWalks(result, model_.totalMassKg());
  }

  const RobotModel& model_;
  const Candidate& candidate_;
  const EvaluationProtocol& protocol_;
  const EvaluationObserver& observer_;
  bool keep_samples_;
  std::vector<SensorSample> samples_;
  SimConfig config_;
  GaitPlanner rest_planner_;
  SensorSuite sensors_;
  std::unique_ptr<PhysicsWorld> world_;
  std::array<Eigen::Vector3d, 4> feet_{};
  std::array<LegAngles, 4> angles_{};
  int steps_per_tick_{1};
  std::int64_t steps_{0};
  bool fell_{false};
  bool diverged_{false};
  bool recording_{false};
  double max_tilt_{0.0};
  std::string fall_reason_;
};

}  // namespace

EvaluationResult evaluateInSimulation(const RobotModel& model, const Candidate& candidate,
                                      const EvaluationProtocol& protocol,
                                      const EvaluationEnvironment& environment,
                                      std::uint64_t noise_seed,
                                      const EvaluationObserver& observer) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  // A gait the legs cannot follow is not walked.
  const GaitPlanner planner(candidate.gait, candidate.morphology, candidate.ground);
  const GaitAnalysis analysis =
      analyzeGait(planner, legGeometries(model, candidate.morphology), environment.voltage_v, 200);
  if (!analysis.reachable) {
    EvaluationResult result;
    result.status = EvaluationStatus::kInvalid;
    const auto& u = *analysis.first_unreachable;
    result.reason = "foot target out of reach: leg " + std::string(legCode(u.leg)) + " at phase " +
                    formatFixed(u.gait_phase, 3);
    result.stability = kFallenStability;
    result.wall_s = elapsed();
    return result;
  }

  EvaluationRun run(model, candidate, protocol, environment, noise_seed, observer);
  EvaluationResult result = run.run();
  result.wall_s = elapsed();
  return result;
}

}  // namespace dyret
