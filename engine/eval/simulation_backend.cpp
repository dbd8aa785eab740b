#include "engine/eval/simulation_backend.h"

#include <cmath>

#include "engine/eval/physics_factory.h"
#include "engine/eval/protocol_runner.h"
#include "engine/kinematics/robot_ik.h"
#include "engine/sim/imu_model.h"

namespace dyret {

namespace {

SimConfig withVoltage(SimConfig config, double voltage_v) {
  config.voltage_v = voltage_v;
  return config;
}

double normal(std::mt19937_64& rng) {
  return std::normal_distribution<double>(0.0, 1.0)(rng);
}

}  // namespace

SimulationBackend::SimulationBackend(const RobotModel& model, const Candidate& candidate,
                                     const EvaluationEnvironment& environment,
                                     std::uint64_t noise_seed, const FallRule& fall_rule,
                                     const EvaluationObserver& observer)
    : config_(withVoltage(environment.sim, environment.voltage_v)),
      fall_rule_(fall_rule),
      observer_(observer),
      sensors_(config_, noise_seed),
      noise_(environment.noise),
      noise_rng_(noise_seed ^ 0xd1b54a32d192ed03ULL),
      ticks_(config_.control_rate_hz, config_.time_step_s) {
  solveRobotIk(model, candidate.morphology, ProtocolRunner::restFeet(candidate), start_angles_);
  // Standing on the ground, clear of the roughest bumps.
  double roughness_rms_m = environment.surface.roughness_rms_m;
  if (environment.course) {
    roughness_rms_m = 0.0;
    for (const Surface& s : environment.course->surfaces()) {
      roughness_rms_m = std::max(roughness_rms_m, s.roughness_rms_m);
    }
  }
  const double clearance = 0.002 + 3.0 * roughness_rms_m;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = standingBaseHeightM(model, candidate.morphology, start_angles_, clearance);
  Surface surface = environment.surface;
  double friction_factor = 1.0;
  double stiffness_factor = 1.0;
  if (noise_.enabled) {
    // The draws come in a fixed order, so a seed gives the same walk at any thread count.
    friction_factor = std::max(0.1, 1.0 + noise_.friction_rel_sd * normal(noise_rng_));
    stiffness_factor = std::max(0.1, 1.0 + noise_.stiffness_rel_sd * normal(noise_rng_));
    surface.friction *= friction_factor;
    surface.contact_stiffness_n_per_m *= stiffness_factor;
    base.linear() =
        Eigen::AngleAxisd(noise_.start_yaw_sd_rad * normal(noise_rng_), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    base.translation().x() = noise_.start_position_sd_m * normal(noise_rng_);
    base.translation().y() = noise_.start_position_sd_m * normal(noise_rng_);
  }
  if (environment.course) {
    auto ground = std::make_shared<CourseGround>(*makeCourseGround(
        *environment.course, environment.course_start_m, environment.terrain_seed));
    for (GroundPatch& patch : ground->patches) {
      patch.surface.friction *= friction_factor;
      patch.surface.contact_stiffness_n_per_m *= stiffness_factor;
    }
    world_ = makePhysicsWorld(model, candidate.morphology, std::move(ground), config_, base,
                              start_angles_);
  } else {
    world_ = makePhysicsWorld(model, candidate.morphology, surface, environment.terrain_seed,
                              config_, base, start_angles_);
  }
  if (environment.sense_terrain) {
    terrain_.emplace(noise_seed ^ 0x8cb92ba72f3d8dd7ULL);  // the depth noise's own stream
  }
  sensors_.setRecording(true);  // cleared at every read()
}

SimulationBackend::~SimulationBackend() = default;

double SimulationBackend::controlPeriodS() const {
  return ticks_.periodS();
}

void SimulationBackend::setTorque(bool on) {
  world_->setTorqueEnabled(on);
}

void SimulationBackend::commandJoints(const std::array<LegAngles, 4>& goals) {
  if (noise_.enabled && noise_.servo_position_sd_rad > 0.0) {
    std::array<LegAngles, 4> noisy = goals;
    for (LegAngles& a : noisy) {
      a.coxa_rad += noise_.servo_position_sd_rad * normal(noise_rng_);
      a.femur_rad += noise_.servo_position_sd_rad * normal(noise_rng_);
      a.tibia_rad += noise_.servo_position_sd_rad * normal(noise_rng_);
    }
    world_->setJointTargets(noisy);
  } else {
    world_->setJointTargets(goals);
  }
  const int steps = ticks_.nextTickSteps();
  for (int s = 0; s < steps && !fallen_; ++s) {
    world_->step();
    ++steps_;
    const PhysicsState& state = world_->state();
    solver_iterations_ += state.solver_iterations;
    sensors_.update(state);
    TiltSample sample{state.time_s, tiltOf(state.base_pose.linear()), state.body_on_ground};
    if (!state.base_pose.matrix().allFinite()) {
      sample.tilt_rad = std::nan("");
    }
    tilt_.push_back(sample);
    fallen_ = fall_rule_.check(sample).has_value();
    if (terrain_) {
      terrain_->afterStep(*world_, state);
    }
  }
  if (observer_) {
    observer_(*world_, sensors_);
  }
}

RobotReading SimulationBackend::read() {
  const PhysicsState& state = world_->state();
  RobotReading r;
  r.time_s = state.time_s;
  r.power_w = sensors_.powerW();
  r.energy_meter_j = sensors_.energyJ();
  for (std::size_t l = 0; l < 4; ++l) {
    r.joint_angles[l] = {state.joints[l][0].position_rad, state.joints[l][1].position_rad,
                         state.joints[l][2].position_rad};
    for (std::size_t j = 0; j < 3; ++j) {
      r.temperature_c[l * 3 + j] = sensors_.temperaturesC()[l][j];
      r.voltage_v[l * 3 + j] = config_.voltage_v;
    }
    r.leg_length_mm[l] = state.extensions[l];
  }
  r.imu = sensors_.imuSamples();
  r.mocap = sensors_.mocapSamples();
  r.tilt = std::move(tilt_);
  tilt_.clear();
  r.position_m = sensors_.lastMocap().position_m;
  if (terrain_) {
    r.terrain = terrain_->take();
  }
  sensors_.clearRecording();
  return r;
}

std::optional<Eigen::Vector3d> SimulationBackend::bodyPosition() const {
  return world_->state().base_pose.translation();
}

}  // namespace dyret
