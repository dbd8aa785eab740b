#include "engine/eval/protocol_runner.h"

#include <cmath>

#include "engine/eval/objectives.h"
#include "engine/gait/start_pose_adjuster.h"
#include "engine/kinematics/robot_ik.h"

namespace dyret {

namespace {

/// Adds up the walks' distance, duration, energy and largest tilt into the result.
void sumWalks(EvaluationResult& result) {
  double roughness = 0.0;
  double hardness = 0.0;
  int sensed = 0;
  for (const WalkMeasurement& w : result.walks) {
    result.distance_m += w.distance_m;
    result.duration_s += w.duration_s;
    result.energy_j += w.energy_j;
    result.max_tilt_rad = std::max(result.max_tilt_rad, w.max_tilt_rad);
    if (w.terrain) {
      roughness += w.terrain->roughness_mse_mm2;
      hardness += w.terrain->hardness;
      ++sensed;
    }
  }
  if (sensed > 0) {
    result.terrain_roughness_mse_mm2 = roughness / sensed;
    result.terrain_hardness = hardness / sensed;
  }
}

/// Scores summed walks that all ended upright: speed and stability averaged over the walks, cost
/// of transport over all of them.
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

}  // namespace

ProtocolRunner::ProtocolRunner(RobotBackend& robot, const RobotModel& model,
                               const EvaluationProtocol& protocol, ProtocolHooks& hooks,
                               bool keep_samples)
    : robot_(robot),
      model_(model),
      protocol_(protocol),
      hooks_(hooks),
      keep_samples_(keep_samples),
      fall_rule_(protocol.fall_tilt_rad) {}

std::array<Eigen::Vector3d, 4> ProtocolRunner::restFeet(const Candidate& candidate) {
  const GaitPlanner rest(candidate.gait, candidate.morphology, candidate.rules());
  std::array<Eigen::Vector3d, 4> feet;
  for (Leg leg : kAllLegs) {
    feet[legIndex(leg)] = rest.restTarget(leg);
  }
  return feet;
}

RobotReading ProtocolRunner::period(const Morphology& morphology,
                                    const std::array<Eigen::Vector3d, 4>& feet) {
  hooks_.beforePeriod();
  std::array<LegAngles, 4> solved = ik_angles_;
  const int unreachable = solveRobotIk(model_, morphology, feet, solved);
  if (unreachable == 0) {
    ik_angles_ = solved;
  } else {
    ++skipped_periods_;  // the whole pose stays: no leg moves on a skipped period
  }
  robot_.commandJoints(hooks_.filter(ik_angles_, unreachable));
  RobotReading reading = robot_.read();
  if (reading.energy_meter_j) {
    last_energy_meter_j_ = reading.energy_meter_j;
  }
  hooks_.observe(reading, morphology);
  return reading;
}

std::optional<ProtocolRunner::Interruption> ProtocolRunner::check(const RobotReading& reading) {
  if (auto seen = hooks_.fallSeen()) {
    return Interruption{ProtocolOutcome::End::kFell, *seen};
  }
  for (const TiltSample& sample : reading.tilt) {
    if (walking_) {
      walk_max_tilt_ = std::max(walk_max_tilt_, sample.tilt_rad);  // NaN leaves it as it is
    }
    if (auto fall = fall_rule_.check(sample)) {
      return Interruption{fall->kind == Fall::Kind::kDiverged ? ProtocolOutcome::End::kDiverged
                                                              : ProtocolOutcome::End::kFell,
                          fall->reason};
    }
  }
  if (auto problem = hooks_.problem(reading)) {
    return Interruption{ProtocolOutcome::End::kProblem, *problem};
  }
  return std::nullopt;
}

WalkMeasurement ProtocolRunner::walk(const Candidate& candidate, const GaitPlanner& planner,
                                     std::optional<Interruption>& interruption) {
  WalkMeasurement m;
  m.direction = planner.direction();
  m.ended_by = WalkEnd::kTimeout;
  walking_ = true;
  walk_max_tilt_ = 0.0;
  std::vector<ImuSample> imu;
  std::vector<MocapSample> mocap;
  std::optional<Eigen::Vector3d> start = robot_.bodyPosition();
  const double energy_start = last_energy_meter_j_.value_or(0.0);
  double summed_energy = 0.0;
  const double period_s = robot_.controlPeriodS();
  const double forward_sign = planner.direction() == WalkDirection::kForward ? 1.0 : -1.0;
  double phase = 0.0;
  double elapsed = 0.0;
  TerrainSummariser terrain;
  for (;;) {
    feet_ = planner.footTargets(phase);
    const RobotReading r = period(candidate.morphology, feet_);
    for (const TerrainReading& t : r.terrain) {
      terrain.add(t);
    }
    phase += planner.frequencyHz() * period_s;
    elapsed += period_s;
    summed_energy += r.power_w * period_s;
    imu.insert(imu.end(), r.imu.begin(), r.imu.end());
    if (keep_samples_) {
      mocap.insert(mocap.end(), r.mocap.begin(), r.mocap.end());
    }
    if (r.position_m) {
      if (!start) {
        start = *r.position_m;
      }
      const Eigen::Vector3d moved = *r.position_m - *start;
      m.distance_m =
          protocol_.forward_axis_only ? forward_sign * moved.y() : std::hypot(moved.x(), moved.y());
    }
    interruption = check(r);
    if (interruption) {
      break;
    }
    if (r.position_m && m.distance_m >= protocol_.distance_m) {
      m.ended_by = WalkEnd::kDistance;
      break;
    }
    if (elapsed >= protocol_.timeout_s - 1e-9) {
      break;
    }
  }
  walking_ = false;
  if (!terrain.empty()) {
    m.terrain = terrain.summary();
  }
  if (keep_samples_) {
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
  m.energy_j = last_energy_meter_j_ ? *last_energy_meter_j_ - energy_start : summed_energy;
  m.max_tilt_rad = walk_max_tilt_;
  m.imu_samples = static_cast<int>(imu.size());
  if (interruption) {
    if (interruption->end == ProtocolOutcome::End::kFell ||
        interruption->end == ProtocolOutcome::End::kDiverged) {
      m.ended_by = WalkEnd::kFall;
      m.stability = kFallenStability;
      m.speed_m_per_min = 0.0;
    }
    return m;
  }
  if (!start) {
    // No pose at all: someone measures the distance.
    const auto measured = hooks_.measuredDistanceM();
    if (!measured) {
      interruption = Interruption{ProtocolOutcome::End::kUnmeasured, "no distance measured"};
      return m;
    }
    m.distance_m = *measured;
  }
  m.stability = stabilityObjective(imu);
  m.speed_m_per_min = speedMPerMin(m.distance_m, m.duration_s);
  return m;
}

ProtocolOutcome ProtocolRunner::run(const Candidate& candidate) {
  samples_.clear();
  skipped_periods_ = 0;
  feet_ = restFeet(candidate);
  ProtocolOutcome outcome;
  EvaluationResult& result = outcome.result;
  std::optional<Interruption> stop;

  hooks_.enter(ProtocolStage::kSettle, WalkDirection::kForward);
  const int settle_periods = static_cast<int>(std::lround(protocol_.settle_s / robot_.controlPeriodS()));
  for (int t = 0; t < settle_periods && !stop; ++t) {
    stop = check(period(candidate.morphology, feet_));
  }
  std::vector<WalkDirection> directions = {WalkDirection::kForward};
  if (protocol_.walk_back) {
    directions.push_back(WalkDirection::kReverse);
  }
  for (WalkDirection direction : directions) {
    if (stop) {
      break;
    }
    const GaitPlanner planner(candidate.gait, candidate.morphology, candidate.rules(), direction);
    hooks_.enter(ProtocolStage::kStartPose, direction);
    StartPoseAdjuster adjuster(feet_, planner.footTargets(0.0));
    std::array<Eigen::Vector3d, 4> targets;
    while (!stop && adjuster.next(targets)) {
      feet_ = targets;
      stop = check(period(candidate.morphology, feet_));
    }
    if (stop) {
      break;
    }
    if (direction == WalkDirection::kForward) {
      hooks_.beforeFirstWalk();
    }
    hooks_.enter(ProtocolStage::kWalk, direction);
    result.walks.push_back(walk(candidate, planner, stop));
  }
  result.samples = std::move(samples_);
  samples_.clear();
  result.skipped_periods = skipped_periods_;

  if (stop && (stop->end == ProtocolOutcome::End::kProblem ||
               stop->end == ProtocolOutcome::End::kUnmeasured)) {
    return ProtocolOutcome{stop->end, stop->reason, {}};
  }
  sumWalks(result);
  if (stop && stop->end == ProtocolOutcome::End::kDiverged) {
    outcome.end = ProtocolOutcome::End::kDiverged;
    outcome.reason = stop->reason;
    result = EvaluationResult{};
    result.status = EvaluationStatus::kInvalid;
    result.reason = stop->reason;
    result.ended_by = WalkEnd::kFall;
    result.stability = kFallenStability;
    result.skipped_periods = skipped_periods_;
    return outcome;
  }
  if (stop) {
    outcome.end = ProtocolOutcome::End::kFell;
    outcome.reason = stop->reason;
    result.status = EvaluationStatus::kFell;
    result.reason = stop->reason;
    result.ended_by = WalkEnd::kFall;
    result.stability = kFallenStability;
    result.speed_m_per_min = 0.0;
    result.cost_of_transport.reset();
    return outcome;
  }
  hooks_.enter(ProtocolStage::kScore, directions.back());
  scoreUprightWalks(result, model_.totalMassKg());
  outcome.end = ProtocolOutcome::End::kWalked;
  return outcome;
}

}  // namespace dyret
