#include "engine/eval/live_simulation.h"

#include <algorithm>

#include "engine/eval/fall_rule.h"
#include "engine/eval/objectives.h"
#include "engine/eval/physics_factory.h"
#include "engine/eval/protocol.h"
#include "engine/kinematics/robot_ik.h"
#include "engine/sim/extension_joints.h"
#include "engine/sim/imu_model.h"

namespace dyret {

namespace {

constexpr double kWindowS = 5.0;
constexpr std::size_t kTraceLength = 150;

Morphology clampedMorphology(const std::array<LegExtension, 4>& legs,
                             const MorphologyLimits& limits) {
  std::array<LegExtension, 4> clamped = legs;
  for (auto& leg : clamped) {
    leg.femur_mm = std::clamp(leg.femur_mm, limits.femur.min_mm, limits.femur.max_mm);
    leg.tibia_mm = std::clamp(leg.tibia_mm, limits.tibia.min_mm, limits.tibia.max_mm);
  }
  return Morphology::perLeg(clamped, limits);
}

}  // namespace

Simulation::Simulation(const RobotModel& model, const Candidate& candidate, const Surface& surface,
                       const SimConfig& config, std::uint64_t seed)
    : model_(model), candidate_(candidate), surface_(surface), config_(config), seed_(seed) {
  config_ = withExtensionJoints(config_);
  build(nullptr);
}

Simulation::~Simulation() = default;

void Simulation::build(const Eigen::Isometry3d* keep_pose) {
  measured_ = candidate_.morphology;
  updatePlanner();
  for (Leg leg : kAllLegs) {
    feet_[legIndex(leg)] = planner_->restTarget(leg);
  }
  solveRobotIk(model_, measured_, feet_, angles_);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  if (keep_pose != nullptr) {
    base.translation().head<2>() = keep_pose->translation().head<2>();
    const double yaw = attitudeOf(keep_pose->linear()).yaw_rad;
    base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  if (course_ground_) {
    // On the ground under the robot, clear of its bumps.
    const double x = base.translation().x(), y = base.translation().y();
    double top = 0.0;
    for (double dx : {-0.4, 0.0, 0.4}) {
      for (double dy : {-0.4, 0.0, 0.4}) {
        top = std::max(top, course_ground_->heightAt(x + dx, y + dy));
      }
    }
    base.translation().z() = top + standingBaseHeightM(model_, measured_, angles_, 0.01);
    world_ = makePhysicsWorld(model_, measured_, course_ground_, config_, base, angles_);
  } else {
    base.translation().z() =
        standingBaseHeightM(model_, measured_, angles_, 0.002 + 3 * surface_.roughness_rms_m);
    world_ = makePhysicsWorld(model_, measured_, surface_, seed_, config_, base, angles_);
  }
  world_->setJointTargets(angles_);
  ticks_ = ControlTicks(config_.control_rate_hz, config_.time_step_s);  // its clock starts at 0
  sensors_ = std::make_unique<SensorSuite>(config_, seed_);
  phase_ = 0.0;
  adjuster_.reset();
  if (walking_) {
    startAdjusting(planner_->footTargets(0.0));
  }
  window_.clear();
  imu_window_.clear();
  for (auto& trace : traces_) {
    trace.clear();
  }
}

void Simulation::updatePlanner() {
  // The ground height follows the measured leg lengths, as on the robot.
  planner_ = std::make_unique<GaitPlanner>(candidate_.gait, measured_, candidate_.rules());
}

void Simulation::setGait(const GaitParams& gait) {
  // The phase is kept, so a new frequency continues where the old one was.
  candidate_.gait = gait;
  updatePlanner();
}

void Simulation::setMorphology(const Morphology& morphology) {
  candidate_.morphology = morphology;
  world_->setExtensionTargets(morphology);
}

void Simulation::setGroundRule(const GroundHeightRule& rule) {
  candidate_.ground = rule;
  updatePlanner();
}

void Simulation::setSurface(const Surface& surface) {
  surface_ = surface;
  const Eigen::Isometry3d pose = world_->state().base_pose;
  build(&pose);
}

void Simulation::setCourse(std::shared_ptr<const Course> course) {
  course_ground_.reset();
  if (course) {
    GroundWindow window;
    window.y_min_m = -2.0;
    window.y_max_m = course->lengthM() + 2.0;
    course_ground_ = makeCourseGround(*course, 0.0, seed_, window);
  }
  const Eigen::Isometry3d pose = world_->state().base_pose;
  build(&pose);
}

void Simulation::setVoltage(double voltage_v) {
  config_.voltage_v = voltage_v;
  world_->setVoltage(voltage_v);
  sensors_->setVoltage(voltage_v);
}

void Simulation::setWalking(bool walking) {
  if (walking == walking_) {
    return;
  }
  walking_ = walking;
  // Step the feet to the gait's start pose, or back under the hips, one leg at a time.
  std::array<Eigen::Vector3d, 4> goal;
  for (Leg leg : kAllLegs) {
    goal[legIndex(leg)] =
        walking ? planner_->footTargets(0.0)[legIndex(leg)] : planner_->restTarget(leg);
  }
  phase_ = 0.0;
  startAdjusting(goal);
}

void Simulation::startAdjusting(const std::array<Eigen::Vector3d, 4>& goal) {
  adjuster_ = std::make_unique<StartPoseAdjuster>(feet_, goal);
}

void Simulation::setSpeedFactor(double factor) {
  speed_factor_ = std::clamp(factor, 0.25, 8.0);
}

void Simulation::reset() {
  config_.voltage_v = world_->config().voltage_v;
  build(nullptr);
}

double Simulation::timeS() const {
  return world_->state().time_s;
}
double Simulation::tickS() const {
  return ticks_.periodS();
}

int Simulation::advance(double wall_seconds) {
  if (paused_) {
    return 0;
  }
  pending_s_ += wall_seconds * speed_factor_;
  int ticks = 0;
  // Never more than a second of simulation per call, so a stalled caller cannot snowball.
  pending_s_ = std::min(pending_s_, 1.0);
  while (pending_s_ >= tickS() - 1e-9) {
    stepTick();
    pending_s_ -= tickS();
    ++ticks;
  }
  return ticks;
}

void Simulation::stepTick() {
  // Follow the measured leg lengths (they creep towards their goal).
  const PhysicsState& before = world_->state();
  const Morphology measured =
      clampedMorphology(before.extensions, MorphologyLimits::fromModel(model_));
  bool changed = false;
  for (Leg leg : kAllLegs) {
    const auto& a = measured.leg(leg);
    const auto& b = measured_.leg(leg);
    changed |= std::abs(a.femur_mm - b.femur_mm) > 0.1 || std::abs(a.tibia_mm - b.tibia_mm) > 0.1;
  }
  if (changed) {
    measured_ = measured;
    updatePlanner();
  }

  std::array<Eigen::Vector3d, 4> adjusted;
  if (adjuster_ && adjuster_->next(adjusted)) {
    feet_ = adjusted;
  } else if (walking_) {
    adjuster_.reset();
    feet_ = planner_->footTargets(phase_);
    phase_ += planner_->frequencyHz() * tickS();
  } else {
    adjuster_.reset();
    for (Leg leg : kAllLegs) {
      feet_[legIndex(leg)] = planner_->restTarget(leg);
    }
  }
  solveRobotIk(model_, measured_, feet_, angles_);
  world_->setJointTargets(angles_);
  const int steps = ticks_.nextTickSteps();
  for (int s = 0; s < steps; ++s) {
    world_->step();
    sensors_->update(world_->state());
  }

  const PhysicsState& state = world_->state();
  window_.push_back({state.time_s, state.base_pose.translation(), sensors_->energyJ()});
  while (!window_.empty() && window_.front().time_s < state.time_s - kWindowS) {
    window_.pop_front();
  }
  imu_window_.push_back(sensors_->lastImu());
  while (imu_window_.size() > static_cast<std::size_t>(kWindowS * config_.control_rate_hz)) {
    imu_window_.pop_front();
  }
  const auto feet = world_->footPositions();
  for (int leg = 0; leg < 4; ++leg) {
    auto& trace = traces_[leg];
    trace.push_back(feet[leg]);
    if (trace.size() > kTraceLength) {
      trace.pop_front();
    }
  }
}

SceneSnapshot Simulation::snapshot() const {
  SceneSnapshot scene = world_->snapshot();
  for (int i = 0; i < 4; ++i) {
    scene.foot_traces[i].assign(traces_[i].begin(), traces_[i].end());
  }
  return scene;
}

LiveReadout Simulation::readout() const {
  LiveReadout r;
  const PhysicsState& state = world_->state();
  r.time_s = state.time_s;
  r.walking = walking_;
  r.tilt_rad = tiltOf(state.base_pose.linear());
  // The evaluations' fall rule, with the protocols' tilt limit.
  r.fallen = FallRule(kFallTiltRad)
                 .check({state.time_s, r.tilt_rad, state.body_on_ground})
                 .has_value();
  r.power_w = sensors_->powerW();
  r.extensions = state.extensions;
  if (window_.size() >= 2) {
    const auto& first = window_.front();
    const auto& last = window_.back();
    const double distance = (last.position_m - first.position_m).head<2>().norm();
    r.speed_m_per_min = speedMPerMin(distance, last.time_s - first.time_s);
    r.cost_of_transport =
        costOfTransport(last.energy_j - first.energy_j, model_.totalMassKg(), distance);
  }
  r.stability = stabilityObjective(std::vector<ImuSample>(imu_window_.begin(), imu_window_.end()));
  return r;
}

}  // namespace dyret
