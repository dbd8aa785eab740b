#include "engine/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/mujoco/mjcf_writer.h"
#include "engine/sim/rigid_bodies.h"
#include "engine/sim/servo_commands.h"
#include "engine/sim/servo_loop.h"
#include "engine/sim/servo_model.h"

namespace dyret {

namespace {

constexpr char kModelFile[] = "dyret.xml";
constexpr double kContactDistanceM = 0.001;  ///< as Bullet's: closer counts as touching

/// MuJoCo's default error handler ends the process; a world reports the error instead. Its
/// warnings (a full contact buffer, an unstable acceleration) are read from mjData.
void throwMujocoError(const char* message) {
  throw Error(std::string("MuJoCo: ") + message);
}
void ignoreMujocoWarning(const char*) {}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwMujocoError;
    mju_user_warning = ignoreMujocoWarning;
  });
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

mjModel* compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(xml.size())) != 0) {
    throw Error("MuJoCo: cannot hold the robot's model in memory");
  }
  const int file = mj_findFileVFS(vfs.get(), kModelFile);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kModelFile, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) {
    throw Error(std::string("MuJoCo refused the robot's model: ") + error);
  }
  return m;
}

Eigen::Isometry3d bodyPose(const mjData* d, int id) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(d->xpos[3 * id], d->xpos[3 * id + 1], d->xpos[3 * id + 2]);
  pose.linear() = Eigen::Quaterniond(d->xquat[4 * id], d->xquat[4 * id + 1], d->xquat[4 * id + 2],
                                     d->xquat[4 * id + 3])
                      .normalized()
                      .toRotationMatrix();
  return pose;
}

}  // namespace

struct MujocoWorld::Impl {
  Impl(WorldGround world_ground, const SimConfig& sim, const std::array<LegAngles, 4>& angles,
       const Morphology& morphology)
      : config(sim), ground(std::move(world_ground)), commands(sim, angles, morphology) {}

  const RobotModel* model{nullptr};
  SimConfig config;
  WorldGround ground;
  std::string mjcf;
  std::unique_ptr<mjModel, ModelDeleter> m;
  std::unique_ptr<mjData, DataDeleter> d;

  std::vector<RigidBody> bodies;
  std::vector<int> body_of_link;
  std::vector<int> mj_body;      ///< MuJoCo body id of each rigid body
  std::vector<int> rigid_of_mj;  ///< rigid body of each MuJoCo body (-1: the world)
  struct Servo {
    int qpos{0}, dof{0}, actuator{0};
    double sign{1.0};
  };
  std::array<std::array<Servo, 3>, 4> servo{};
  struct Extension {
    int qpos{-1}, equality{-1};  ///< -1: baked in
    double sign{1.0};
  };
  std::array<std::array<Extension, 2>, 4> extension{};
  std::array<int, 4> foot_body{};
  ServoCommands commands;
  bool base_held{false};
  std::array<double, 7> held_qpos{};
  Eigen::Vector3d base_push_n{Eigen::Vector3d::Zero()};
  bool unstable{false};
  PhysicsState state;

  void build(const Morphology& morphology, const Eigen::Isometry3d& base_pose,
             const std::array<LegAngles, 4>& angles);
  void setHeightfields();
  void readState();
  /// Bodies' poses at the present joint angles: mj_step leaves those of the step's start, and
  /// only the feet and a snapshot need them, so they are brought up to date when asked.
  void updateKinematics() {
    if (!kinematics_current) {
      mj_kinematics(m.get(), d.get());
      kinematics_current = true;
    }
  }
  bool kinematics_current{true};
  bool isGround(int geom) const { return m->geom_bodyid[geom] == 0; }
};

void MujocoWorld::Impl::setHeightfields() {
  const auto fill = [&](int index, int columns, int rows, float lo, float hi, auto height) {
    const int id = mj_name2id(m.get(), mjOBJ_HFIELD, mujocoHeightfieldName(index).c_str());
    if (id < 0)
      return;  // a flat patch: a slab
    const double range = std::max(double(hi) - double(lo), 1e-6);
    float* data = m->hfield_data + m->hfield_adr[id];
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c) {
        data[r * columns + c] = float((double(height(c, r)) - double(lo)) / range);
      }
    }
  };
  if (const CourseGround* course = ground.course()) {
    for (std::size_t p = 0; p < course->patches.size(); ++p) {
      const GroundPatch& patch = course->patches[p];
      const auto [lo, hi] = patchHeightRange(*course, patch);
      fill(int(p), patch.last_column - patch.first_column + 1, patch.last_row - patch.first_row + 1,
           lo, hi, [&](int c, int r) {
             return course->heightSample(patch.first_column + c, patch.first_row + r);
           });
    }
  } else if (const Heightfield* field = ground.roughField()) {
    const int n = field->samples_per_side;
    fill(0, n, n, field->min_height_m, field->max_height_m, [&](int c, int r) {
      return field->heights_m[std::size_t(r) * std::size_t(n) + std::size_t(c)];
    });
  }
}

void MujocoWorld::Impl::build(const Morphology& morphology, const Eigen::Isometry3d& base_pose,
                              const std::array<LegAngles, 4>& angles) {
  bodies = splitIntoBodies(*model, morphology, config.extensions_as_joints, body_of_link);
  mjcf = writeMjcf(*model, bodies, ground, config);
  installHandlers();
  m.reset(compile(mjcf));
  setHeightfields();
  d.reset(mj_makeData(m.get()));

  mj_body.resize(bodies.size());
  rigid_of_mj.assign(std::size_t(m->nbody), -1);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    mj_body[b] = mj_name2id(m.get(), mjOBJ_BODY, mujocoBodyName(int(b)).c_str());
    rigid_of_mj[std::size_t(mj_body[b])] = int(b);
  }
  const auto body_of_joint = [&](int joint) {
    for (std::size_t b = 1; b < bodies.size(); ++b) {
      if (bodies[b].joint == joint)
        return int(b);
    }
    return -1;
  };
  const auto actuator_of = [&](int joint_id) {
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trnid[2 * a] == joint_id)
        return a;
    }
    return -1;
  };

  // The base where it starts: the free joint's position and orientation.
  const Eigen::Quaterniond q(base_pose.rotation());
  const double base_qpos[7] = {base_pose.translation().x(),
                               base_pose.translation().y(),
                               base_pose.translation().z(),
                               q.w(),
                               q.x(),
                               q.y(),
                               q.z()};
  std::copy(base_qpos, base_qpos + 7, d->qpos);

  for (const auto& leg : model->legs()) {
    const int l = legIndex(leg.leg);
    const int joints[3] = {leg.coxa_joint, leg.femur_joint, leg.tibia_joint};
    const double signs[3] = {leg.coxa_axis_sign, leg.femur_axis_sign, leg.tibia_axis_sign};
    const double start[3] = {angles[l].coxa_rad, angles[l].femur_rad, angles[l].tibia_rad};
    for (int j = 0; j < 3; ++j) {
      const int b = body_of_joint(joints[j]);
      const int joint_id = mj_name2id(m.get(), mjOBJ_JOINT, mujocoJointName(b).c_str());
      Servo& s = servo[l][j];
      s.qpos = m->jnt_qposadr[joint_id];
      s.dof = m->jnt_dofadr[joint_id];
      s.actuator = actuator_of(joint_id);
      s.sign = signs[j];
      // The gear train's Coulomb friction: MuJoCo's own joint friction loss, made nearly hard
      // (impedance 0.999 against the default 0.9) so that a load under the friction does not
      // creep the joint as a soft constraint lets it.
      m->dof_frictionloss[s.dof] = config.servo_friction_nm;
      // The rotor through the gears: MuJoCo's joint armature, exactly what it is.
      m->dof_armature[s.dof] =
          config.servo_rotor_inertia ? config.servos[std::size_t(j)]->rotor_inertia_kg_m2 : 0.0;
      m->dof_solimp[s.dof * mjNIMP] = 0.999;
      m->dof_solimp[s.dof * mjNIMP + 1] = 0.999;
      d->qpos[s.qpos] = s.sign * start[j];
    }
    const int extension_joints[2] = {leg.femur_extension_joint, leg.tibia_extension_joint};
    const double extension_signs[2] = {leg.femur_extension_sign, leg.tibia_extension_sign};
    const double ext_m[2] = {morphology.leg(leg.leg).femur_mm / 1000.0,
                             morphology.leg(leg.leg).tibia_mm / 1000.0};
    for (int k = 0; k < 2; ++k) {
      const int b = extension_joints[k] >= 0 ? body_of_joint(extension_joints[k]) : -1;
      if (b < 0)
        continue;
      const int joint_id = mj_name2id(m.get(), mjOBJ_JOINT, mujocoJointName(b).c_str());
      Extension& e = extension[l][k];
      e.qpos = m->jnt_qposadr[joint_id];
      e.equality = mj_name2id(m.get(), mjOBJ_EQUALITY, mujocoExtensionName(b).c_str());
      e.sign = extension_signs[k];
      m->eq_data[mjNEQDATA * e.equality] = e.sign * ext_m[k];
      d->qpos[e.qpos] = e.sign * ext_m[k];
    }
    foot_body[l] = body_of_link[std::size_t(leg.foot_link)];
  }
  mj_forward(m.get(), d.get());
}

MujocoWorld::MujocoWorld(const RobotModel& model, const Morphology& morphology,
                         const Surface& surface, std::uint64_t terrain_seed,
                         const SimConfig& config, const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : MujocoWorld(model, morphology, WorldGround(surface, terrain_seed), config, base_pose,
                  initial_angles) {}

MujocoWorld::MujocoWorld(const RobotModel& model, const Morphology& morphology,
                         std::shared_ptr<const CourseGround> ground, const SimConfig& config,
                         const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : MujocoWorld(model, morphology, WorldGround(std::move(ground)), config, base_pose,
                  initial_angles) {}

MujocoWorld::MujocoWorld(const RobotModel& model, const Morphology& morphology, WorldGround ground,
                         const SimConfig& config, const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : impl_(std::make_unique<Impl>(std::move(ground), config, initial_angles, morphology)) {
  Impl& w = *impl_;
  w.model = &model;
  w.build(morphology, base_pose, initial_angles);
  setVoltage(config.voltage_v);
  w.readState();
}

MujocoWorld::~MujocoWorld() = default;

void MujocoWorld::setJointTargets(const std::array<LegAngles, 4>& targets) {
  impl_->commands.setJointTargets(targets);
}

void MujocoWorld::setExtensionTargets(const Morphology& morphology) {
  impl_->commands.setExtensionTargets(morphology);
}

void MujocoWorld::setVoltage(double voltage_v) {
  impl_->config.voltage_v = voltage_v;
  impl_->commands.setVoltage(impl_->config.servos, voltage_v);
}

void MujocoWorld::setTorqueEnabled(bool enabled) {
  impl_->commands.torque_enabled = enabled;
}

void MujocoWorld::setServoSettings(int leg, int joint, const ServoSettings& settings) {
  impl_->commands.settings[std::size_t(leg)][std::size_t(joint)] = settings;
}

void MujocoWorld::setBaseHeld(bool held) {
  Impl& w = *impl_;
  w.base_held = held;
  std::copy(w.d->qpos, w.d->qpos + 7, w.held_qpos.begin());
  std::fill(w.d->qvel, w.d->qvel + 6, 0.0);
}

void MujocoWorld::setBasePush(const Eigen::Vector3d& force_n) {
  impl_->base_push_n = force_n;
}

void MujocoWorld::step() {
  Impl& w = *impl_;
  if (w.unstable) {
    w.state.time_s += w.config.time_step_s;
    return;
  }
  mjModel* m = w.m.get();
  mjData* d = w.d.get();
  const double dt = w.config.time_step_s;
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const Impl::Servo& s = w.servo[l][j];
      const ServoSettings& settings = w.commands.settings[l][j];
      const bool driven = w.commands.driven(l, j);
      const ServoLoop::Output loop =
          w.commands.loops[l][j].advance(w.commands.targets[l][j], s.sign, d->qpos[s.qpos],
                                         settings, w.config.servo_backlash_rad, driven, dt);
      const ServoModel& motor = w.commands.servos[j];
      // tau = k_t d V / R (the drive) - (k_t k_e / R) w (the back-EMF: joint damping). Torque
      // off: the bridge is open, no drive and no braking.
      d->ctrl[s.actuator] = driven ? motor.torqueNm(loop.duty, 0.0) : 0.0;
      m->dof_damping[s.dof] = driven ? motor.backEmfDampingNmS() : 0.0;
      JointReading& r = w.state.joints[l][j];
      r.duty = loop.duty;
      r.trajectory_rad = loop.setpoint_rad;
    }
    for (int k = 0; k < 2; ++k) {
      const Impl::Extension& e = w.extension[l][k];
      if (e.equality < 0)
        continue;
      const auto& leg = w.model->legs()[std::size_t(l)];
      const Joint& joint = w.model->joints()[std::size_t(k == 0 ? leg.femur_extension_joint
                                                                : leg.tibia_extension_joint)];
      const double setpoint = w.commands.advanceExtension(l, k, joint.velocity, dt);
      m->eq_data[mjNEQDATA * e.equality] = e.sign * setpoint;
    }
  }
  const int base = w.mj_body[0];
  for (int i = 0; i < 3; ++i)
    d->xfrc_applied[6 * base + i] = w.base_push_n[i];
  mj_step(m, d);
  if (w.base_held) {
    std::copy(w.held_qpos.begin(), w.held_qpos.end(), d->qpos);
    std::fill(d->qvel, d->qvel + 6, 0.0);
  }
  // MuJoCo resets a simulation whose accelerations diverged; the world reports it instead.
  if (d->warning[mjWARN_BADQACC].number > 0) {
    w.unstable = true;
  }
  // A full contact or constraint buffer drops contacts: a limit of the model, not of the gait.
  if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0) {
    throw Error("MuJoCo: more contacts than the world holds (" + std::to_string(m->nconmax) +
                " contacts, " + std::to_string(m->njmax) + " constraint rows)");
  }
  w.kinematics_current = false;
  w.state.time_s += dt;
  w.readState();
}

void MujocoWorld::Impl::readState() {
  if (unstable) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    state.base_pose.translation().setConstant(nan);
    state.base_pose.linear().setConstant(nan);
    state.base_com_m.setConstant(nan);
    state.base_velocity_m_per_s.setConstant(nan);
    return;
  }
  const mjData* data = d.get();
  // The base from its free joint (the body's frame is the joint's), at the new positions.
  state.base_pose = Eigen::Isometry3d::Identity();
  state.base_pose.translation() = Eigen::Vector3d(data->qpos[0], data->qpos[1], data->qpos[2]);
  state.base_pose.linear() =
      Eigen::Quaterniond(data->qpos[3], data->qpos[4], data->qpos[5], data->qpos[6])
          .normalized()
          .toRotationMatrix();
  state.base_com_m = state.base_pose * bodies[0].com_m;
  // The free joint's velocity: linear at the body's origin (world), angular in the body frame.
  const Eigen::Vector3d omega =
      state.base_pose.linear() * Eigen::Vector3d(data->qvel[3], data->qvel[4], data->qvel[5]);
  state.base_angular_velocity_rad_per_s = omega;
  state.base_velocity_m_per_s = Eigen::Vector3d(data->qvel[0], data->qvel[1], data->qvel[2]) +
                                omega.cross(state.base_com_m - state.base_pose.translation());
  state.solver_iterations = data->solver_iter;

  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const Servo& s = servo[l][j];
      JointReading& r = state.joints[l][j];
      r.position_rad = s.sign * data->qpos[s.qpos];
      r.velocity_rad_per_s = s.sign * data->qvel[s.dof];
      // The torque the step applied: the drive less the damping at the new speed (implicit),
      // which is the motor's torque-speed line at the step's duty and that speed.
      const double damping = m->dof_damping[s.dof];
      r.torque_nm =
          damping > 0.0 ? s.sign * (data->ctrl[s.actuator] - damping * data->qvel[s.dof]) : 0.0;
      r.max_torque_nm = std::abs(r.torque_nm);
    }
    for (int k = 0; k < 2; ++k) {
      const Extension& e = extension[l][k];
      const double value_m =
          e.qpos >= 0 ? e.sign * data->qpos[e.qpos] : commands.extension_setpoint_m[l][k];
      (k == 0 ? state.extensions[l].femur_mm : state.extensions[l].tibia_mm) = 1000.0 * value_m;
    }
    state.feet[l] = FootReading{};
  }

  state.body_on_ground = false;
  state.contact_points = 0;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& contact = data->contact[i];
    if (contact.dist > kContactDistanceM)
      continue;
    const bool ground1 = isGround(contact.geom1);
    const bool ground2 = isGround(contact.geom2);
    if (ground1 == ground2)
      continue;
    const int robot_geom = ground1 ? contact.geom2 : contact.geom1;
    const int body = rigid_of_mj[std::size_t(m->geom_bodyid[robot_geom])];
    ++state.contact_points;
    if (body == 0)
      state.body_on_ground = true;
    mjtNum local[6];
    mj_contactForce(m.get(), data, i, local);
    // In the contact frame (normal, two tangents; the normal from geom1 to geom2): the force
    // geom1 exerts on geom2.
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) {
      force += local[a] * Eigen::Vector3d(contact.frame[3 * a], contact.frame[3 * a + 1],
                                          contact.frame[3 * a + 2]);
    }
    for (int l = 0; l < 4; ++l) {
      if (foot_body[l] == body) {
        state.feet[l].in_contact = true;
        state.feet[l].force_n += ground1 ? force : Eigen::Vector3d(-force);
      }
    }
  }
}

const PhysicsState& MujocoWorld::state() const {
  return impl_->state;
}
const SimConfig& MujocoWorld::config() const {
  return impl_->config;
}
const WorldGround& MujocoWorld::ground() const {
  return impl_->ground;
}
const std::string& MujocoWorld::mjcf() const {
  return impl_->mjcf;
}

std::array<Eigen::Vector3d, 4> MujocoWorld::footPositions() const {
  Impl& w = *impl_;
  w.updateKinematics();
  std::array<Eigen::Vector3d, 4> feet;
  for (int l = 0; l < 4; ++l) {
    const int b = w.foot_body[l];
    const Eigen::Isometry3d body = bodyPose(w.d.get(), w.mj_body[std::size_t(b)]);
    const int foot_link = w.model->legs()[std::size_t(l)].foot_link;
    for (const auto& [link, pose] : w.bodies[std::size_t(b)].members) {
      if (link == foot_link)
        feet[l] = body * pose.translation();
    }
  }
  return feet;
}

SceneSnapshot MujocoWorld::snapshot() const {
  Impl& w = *impl_;
  w.updateKinematics();
  SceneSnapshot scene;
  scene.time_s = w.state.time_s;
  scene.base_pose = w.state.base_pose;
  w.ground.describe(scene);
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const Eigen::Isometry3d body = bodyPose(w.d.get(), w.mj_body[b]);
    for (const auto& [link, pose] : w.bodies[b].members) {
      for (const Shape& shape : w.model->links()[std::size_t(link)].visuals) {
        scene.shapes.push_back(
            SceneShape{shape.type, shape.size, body * pose * shape.origin, shape.rgba, link});
      }
    }
  }
  for (int i = 0; i < w.d->ncon; ++i) {
    const mjContact& contact = w.d->contact[i];
    if (contact.dist <= kContactDistanceM) {
      scene.contact_points.emplace_back(contact.pos[0], contact.pos[1], contact.pos[2]);
    }
  }
  return scene;
}

}  // namespace dyret
