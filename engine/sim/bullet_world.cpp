#include "engine/sim/bullet_world.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/demand.h"
#include "engine/model/servo_spec.h"
#include "engine/model/supply_voltage.h"
#include "engine/sim/bullet_conversions.h"
#include "engine/sim/rigid_bodies.h"
#include "engine/sim/servo_commands.h"
#include "engine/sim/servo_model.h"
#include "engine/sim/terrain.h"

namespace dyret {

using bullet::toBt;
using bullet::toEigen;

namespace {

constexpr int kGroundGroup = 1;
constexpr int kRobotGroup = 2;
constexpr int kGroundUserIndex = -100;

std::unique_ptr<btCollisionShape> makeShape(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::kBox:
      return std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(shape.size / 2.0)));
    case Shape::Type::kCylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(
          btScalar(shape.size.x()), btScalar(shape.size.x()), btScalar(shape.size.y() / 2)));
    case Shape::Type::kSphere:
      return std::make_unique<btSphereShape>(btScalar(shape.size.x()));
  }
  return nullptr;
}

}  // namespace

struct BulletWorld::Impl {
  Impl(WorldGround world_ground, const SimConfig& sim, const std::array<LegAngles, 4>& angles,
       const Morphology& morphology)
      : config(sim), ground(std::move(world_ground)), commands(sim, angles, morphology) {}
  const RobotModel* model{nullptr};
  SimConfig config;
  WorldGround ground;

  // Bullet world, in construction order (destroyed in reverse).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btCollisionShape> placeholder_shape{
      std::make_unique<btSphereShape>(btScalar(0.001))};
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;            // [leg * 3 + joint]
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> extension_motors;  // [leg * 2 + k]
  /// The servos' gear friction: a motor towards zero speed with at most the friction's torque,
  /// one per servo when SimConfig::servo_friction_nm > 0, none otherwise.
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> friction_motors;

  /// One static body of the ground: the whole of a surface's, or one patch of a course's.
  struct GroundBody {
    std::vector<float> heights;  ///< the patch's own samples (a heightfield keeps a pointer)
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<GroundBody> ground_bodies;

  std::vector<RigidBody> bodies;
  std::vector<int> body_of_link;
  std::array<std::array<int, 3>, 4> joint_link{};  // Bullet link index per servo
  std::array<std::array<double, 3>, 4> joint_sign{};
  std::array<std::array<int, 2>, 4> extension_link{};  // -1 when baked
  std::array<std::array<double, 2>, 4> extension_sign{};
  std::array<int, 4> foot_body{};
  ServoCommands commands;
  Eigen::Vector3d base_push_n{Eigen::Vector3d::Zero()};  ///< external force on the body (world)
  bool stepped{false};
  /// ServoDrive::kJointTorque: which servos are joint torques this control period, and the
  /// torque each was given (engine convention).
  std::array<std::array<bool, 3>, 4> explicit_servo{};
  std::array<std::array<double, 3>, 4> joint_torque_nm{};
  double mobility_due_s{0.0};
  std::vector<btScalar> unit_torque;
  std::vector<btScalar> acceleration;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  PhysicsState state;
  /// The solver's report of each step, kept so its storage is reused rather than reallocated.
  btAlignedObjectArray<btSolverAnalyticsData> analytics;

  void buildGround();
  void buildCourseGround();
  void addGroundBody(GroundBody body, const Eigen::Isometry3d& pose, const Surface& surface);
  void buildRobot(const Morphology& morphology, const Eigen::Isometry3d& base_pose,
                  const std::array<LegAngles, 4>& angles);
  void readState();
  void chooseExplicitServos();
};

void BulletWorld::Impl::chooseExplicitServos() {
  // Bullet's articulated-body pass is valid once a step has run; before it every servo is a row.
  if (!stepped || state.time_s + 1e-9 < mobility_due_s)
    return;
  mobility_due_s = state.time_s + 1.0 / config.control_rate_hz;
  const std::size_t dofs = std::size_t(6 + multibody->getNumDofs());
  unit_torque.assign(dofs, 0);
  acceleration.assign(dofs, 0);
  const double dt = config.time_step_s;
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const std::size_t dof = 6 + std::size_t(multibody->getLink(joint_link[l][j]).m_dofOffset);
      unit_torque[dof] = 1;
      multibody->calcAccelerationDeltasMultiDof(unit_torque.data(), acceleration.data(),
                                                scratch_r, scratch_v);
      unit_torque[dof] = 0;
      // The joint's acceleration per N m with no contact: an upper bound (contacts lower it).
      const double free_mobility = double(acceleration[dof]);
      // The back-EMF damping b = k_t k_e / R, explicit over a step, changes the joint's speed
      // by b dt mobility of it: below 1 it cannot reverse the speed (stable, no ringing). The
      // light tibia is past that at 250 Hz (1.3 on an MX-64AT, 3.6 on an MX-106): a row.
      const double damping = commands.servos[std::size_t(j)].backEmfDampingNmS();
      explicit_servo[l][j] = damping * dt * free_mobility < 1.0;
    }
  }
}

void BulletWorld::Impl::addGroundBody(GroundBody body, const Eigen::Isometry3d& pose,
                                       const Surface& ground_surface) {
  body.motion = std::make_unique<btDefaultMotionState>(toBt(pose));
  btRigidBody::btRigidBodyConstructionInfo info(0, body.motion.get(), body.shape.get());
  body.body = std::make_unique<btRigidBody>(info);
  body.body->setFriction(btScalar(ground_surface.friction));
  body.body->setRestitution(btScalar(ground_surface.restitution));
  body.body->setContactStiffnessAndDamping(btScalar(ground_surface.contact_stiffness_n_per_m),
                                           btScalar(ground_surface.contact_damping_n_s_per_m));
  body.body->setUserIndex(kGroundUserIndex);
  world->addRigidBody(body.body.get(), kGroundGroup, kRobotGroup);
  ground_bodies.push_back(std::move(body));
}

void BulletWorld::Impl::buildGround() {
  if (ground.course()) {
    buildCourseGround();
    return;
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  GroundBody body;
  if (const Heightfield* field = ground.roughField()) {
    auto shape = std::make_unique<btHeightfieldTerrainShape>(
        field->samples_per_side, field->samples_per_side, field->heights_m.data(),
        field->min_height_m, field->max_height_m, 2, false);
    shape->setLocalScaling(btVector3(btScalar(field->spacing_m), btScalar(field->spacing_m), 1));
    // Bullet centres the field on the middle of its height range.
    pose.translation().z() = 0.5 * (field->min_height_m + field->max_height_m);
    body.shape = std::move(shape);
  } else {
    body.shape = std::make_unique<btBoxShape>(btVector3(50, 50, 0.5));
    pose.translation().z() = -0.5;
  }
  addGroundBody(std::move(body), pose, ground.surface());
}

void BulletWorld::Impl::buildCourseGround() {
  const CourseGround& course = *ground.course();
  for (const GroundPatch& patch : course.patches) {
    GroundBody body;
    const int columns = patch.last_column - patch.first_column + 1;
    const int rows = patch.last_row - patch.first_row + 1;
    for (int j = patch.first_row; j <= patch.last_row; ++j) {
      for (int i = patch.first_column; i <= patch.last_column; ++i) {
        body.heights.push_back(course.heightSample(i, j));
      }
    }
    const auto [lo, hi] = std::minmax_element(body.heights.begin(), body.heights.end());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = 0.5 * (patch.x_min_m + patch.x_max_m);
    pose.translation().y() = 0.5 * (patch.y_min_m + patch.y_max_m);
    if (*lo == 0.0F && *hi == 0.0F) {
      // Flat: a slab is cheaper to collide with than a grid of zeros.
      body.heights.clear();
      body.shape = std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * (patch.x_max_m - patch.x_min_m)),
                                                          btScalar(0.5 * (patch.y_max_m - patch.y_min_m)),
                                                          btScalar(0.5)));
      pose.translation().z() = -0.5;
    } else {
      auto field = std::make_unique<btHeightfieldTerrainShape>(columns, rows, body.heights.data(),
                                                               *lo, *hi, 2, false);
      field->setLocalScaling(btVector3(btScalar(course.spacing_m), btScalar(course.spacing_m), 1));
      pose.translation().z() = 0.5 * (double(*lo) + double(*hi));
      body.shape = std::move(field);
    }
    addGroundBody(std::move(body), pose, patch.surface);
  }
}

void BulletWorld::Impl::buildRobot(const Morphology& morphology,
                                    const Eigen::Isometry3d& base_pose,
                                    const std::array<LegAngles, 4>& angles) {
  bodies = splitIntoBodies(*model, morphology, config.extensions_as_joints, body_of_link);
  if (config.servo_rotor_inertia) {
    addRotorInertiaToBodies(bodies, *model, config.servos);
  }
  const int link_count = static_cast<int>(bodies.size()) - 1;
  const RigidBody& base = bodies[0];
  multibody = std::make_unique<btMultiBody>(link_count, btScalar(base.mass_kg),
                                            toBt(base.principal_inertia), false, false);
  multibody->setBasePos(toBt(Eigen::Vector3d(base_pose * base.com_m)));
  multibody->setWorldToBaseRot(toBt(Eigen::Quaterniond(base_pose.rotation()).inverse()));

  for (int b = 1; b <= link_count; ++b) {
    const RigidBody& body = bodies[b];
    const RigidBody& parent = bodies[body.parent_body];
    const Joint& joint = model->joints()[body.joint];
    const btQuaternion parent_to_this =
        toBt(Eigen::Quaterniond(body.joint_frame_in_parent.rotation()).inverse());
    const btVector3 parent_com_to_pivot =
        toBt(Eigen::Vector3d(body.joint_frame_in_parent.translation() - parent.com_m));
    const btVector3 pivot_to_com = toBt(body.com_m);
    if (body.prismatic) {
      multibody->setupPrismatic(b - 1, btScalar(body.mass_kg), toBt(body.principal_inertia),
                                body.parent_body - 1, parent_to_this, toBt(joint.axis),
                                parent_com_to_pivot, pivot_to_com, true);
    } else {
      multibody->setupRevolute(b - 1, btScalar(body.mass_kg), toBt(body.principal_inertia),
                               body.parent_body - 1, parent_to_this, toBt(joint.axis),
                               parent_com_to_pivot, pivot_to_com, true);
    }
  }
  multibody->finalizeMultiDof();
  multibody->setHasSelfCollision(false);
  multibody->setUseGyroTerm(true);
  multibody->setLinearDamping(0);
  multibody->setAngularDamping(0);
  multibody->setCanSleep(false);

  // Which Bullet link drives each servo and extension.
  const auto link_of_joint = [&](int joint) {
    for (int b = 1; b <= link_count; ++b) {
      if (bodies[b].joint == joint) {
        return b - 1;
      }
    }
    return -1;
  };
  for (const auto& leg : model->legs()) {
    const int l = legIndex(leg.leg);
    joint_link[l] = {link_of_joint(leg.coxa_joint), link_of_joint(leg.femur_joint),
                     link_of_joint(leg.tibia_joint)};
    joint_sign[l] = {leg.coxa_axis_sign, leg.femur_axis_sign, leg.tibia_axis_sign};
    extension_link[l] = {
        leg.femur_extension_joint >= 0 ? link_of_joint(leg.femur_extension_joint) : -1,
        leg.tibia_extension_joint >= 0 ? link_of_joint(leg.tibia_extension_joint) : -1};
    extension_sign[l] = {leg.femur_extension_sign, leg.tibia_extension_sign};
    foot_body[l] = body_of_link[leg.foot_link];
    const LegAngles& a = angles[l];
    const double q[3] = {a.coxa_rad, a.femur_rad, a.tibia_rad};
    for (int j = 0; j < 3; ++j) {
      multibody->setJointPos(joint_link[l][j], btScalar(joint_sign[l][j] * q[j]));
    }
    const double ext_m[2] = {morphology.leg(leg.leg).femur_mm / 1000.0,
                             morphology.leg(leg.leg).tibia_mm / 1000.0};
    for (int k = 0; k < 2; ++k) {
      if (extension_link[l][k] >= 0) {
        multibody->setJointPos(extension_link[l][k], btScalar(extension_sign[l][k] * ext_m[k]));
      }
    }
  }
  world->addMultiBody(multibody.get());

  // Colliders: the base and the feet (or every link), one compound shape per body.
  const auto is_foot_link = [&](int link) {
    return std::any_of(model->legs().begin(), model->legs().end(),
                       [link](const LegDescription& leg) { return leg.foot_link == link; });
  };
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    auto compound = std::make_unique<btCompoundShape>(false, 4);
    for (const auto& [link, pose] : bodies[b].members) {
      if (!(config.all_links_collide || b == 0 || is_foot_link(link))) {
        continue;
      }
      for (const Shape& shape : model->links()[link].collisions) {
        auto child = makeShape(shape);
        const Eigen::Isometry3d in_com =
            Eigen::Translation3d(-bodies[b].com_m) * pose * shape.origin;
        compound->addChildShape(toBt(in_com), child.get());
        shapes.push_back(std::move(child));
      }
    }
    // Every link needs a collider, even one that touches nothing: Bullet gathers a multibody's
    // joint motors into simulation islands through its link colliders, and a motor on a link
    // without one is silently never solved.
    const bool collides = compound->getNumChildShapes() > 0;
    if (!collides) {
      compound->addChildShape(btTransform::getIdentity(), placeholder_shape.get());
    }
    auto collider =
        std::make_unique<btMultiBodyLinkCollider>(multibody.get(), static_cast<int>(b) - 1);
    collider->setCollisionShape(compound.get());
    collider->setFriction(1);
    collider->setRestitution(1);  // combined restitution is the product: the ground's value
    collider->setUserIndex(static_cast<int>(b));
    world->addCollisionObject(collider.get(), kRobotGroup, collides ? kGroundGroup : 0);
    if (b == 0) {
      multibody->setBaseCollider(collider.get());
    } else {
      multibody->getLink(static_cast<int>(b) - 1).m_collider = collider.get();
    }
    shapes.push_back(std::move(compound));
    colliders.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);

  // One motor per servo; extension motors when the extensions are joints.
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      auto motor =
          std::make_unique<btMultiBodyJointMotor>(multibody.get(), joint_link[l][j], 0, 0, 0);
      motor->finalizeMultiDof();  // allocates the impulse buffer read back after each step
      world->addMultiBodyConstraint(motor.get());
      motors.push_back(std::move(motor));
      if (config.servo_friction_nm > 0.0) {
        // Coulomb friction as Bullet models joint friction: a row holding the joint's speed at
        // zero that gives way at the friction's torque (it sticks, then slides against it).
        auto friction = std::make_unique<btMultiBodyJointMotor>(
            multibody.get(), joint_link[l][j], 0,
            btScalar(config.servo_friction_nm * config.time_step_s));
        world->addMultiBodyConstraint(friction.get());
        friction_motors.push_back(std::move(friction));
      }
    }
    for (int k = 0; k < 2; ++k) {
      if (extension_link[l][k] < 0) {
        continue;
      }
      const Joint& joint = model->joints()[k == 0 ? model->legs()[l].femur_extension_joint
                                                  : model->legs()[l].tibia_extension_joint];
      auto motor = std::make_unique<btMultiBodyJointMotor>(
          multibody.get(), extension_link[l][k], 0, 0, btScalar(joint.effort * config.time_step_s));
      world->addMultiBodyConstraint(motor.get());
      extension_motors.push_back(std::move(motor));
    }
  }
}

BulletWorld::BulletWorld(const RobotModel& model, const Morphology& morphology,
                         const Surface& surface, std::uint64_t terrain_seed,
                         const SimConfig& config, const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : BulletWorld(model, morphology, WorldGround(surface, terrain_seed), config, base_pose,
                  initial_angles) {}

BulletWorld::BulletWorld(const RobotModel& model, const Morphology& morphology,
                         std::shared_ptr<const CourseGround> ground, const SimConfig& config,
                         const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : BulletWorld(model, morphology, WorldGround(std::move(ground)), config, base_pose,
                  initial_angles) {}

BulletWorld::BulletWorld(const RobotModel& model, const Morphology& morphology, WorldGround ground,
                         const SimConfig& config, const Eigen::Isometry3d& base_pose,
                         const std::array<LegAngles, 4>& initial_angles)
    : impl_(std::make_unique<Impl>(std::move(ground), config, initial_angles, morphology)) {
  Impl& d = *impl_;
  d.model = &model;
  d.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  d.dispatcher = std::make_unique<btCollisionDispatcher>(d.collision_config.get());
  d.broadphase = std::make_unique<btDbvtBroadphase>();
  d.solver = std::make_unique<btMultiBodyConstraintSolver>();
  d.world = std::make_unique<btMultiBodyDynamicsWorld>(d.dispatcher.get(), d.broadphase.get(),
                                                       d.solver.get(), d.collision_config.get());
  d.world->setGravity(btVector3(0, 0, btScalar(-9.81)));
  btContactSolverInfo& solver_info = d.world->getSolverInfo();
  solver_info.m_numIterations = config.solver_iterations;
  solver_info.m_leastSquaresResidualThreshold = btScalar(config.solver_residual_threshold);
  solver_info.m_reportSolverAnalytics = 1;  // iterations used, for the benchmark
  if (config.solver_warm_start) {
    solver_info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  }
  d.buildGround();
  d.buildRobot(morphology, base_pose, initial_angles);
  setVoltage(config.voltage_v);
  d.readState();
}

BulletWorld::~BulletWorld() {
  Impl& d = *impl_;
  for (auto& motor : d.motors) {
    d.world->removeMultiBodyConstraint(motor.get());
  }
  for (auto& motor : d.extension_motors) {
    d.world->removeMultiBodyConstraint(motor.get());
  }
  for (auto& motor : d.friction_motors) {
    d.world->removeMultiBodyConstraint(motor.get());
  }
  for (auto& collider : d.colliders) {
    d.world->removeCollisionObject(collider.get());
  }
  d.world->removeMultiBody(d.multibody.get());
  for (auto& ground : d.ground_bodies) {
    d.world->removeRigidBody(ground.body.get());
  }
}

void BulletWorld::setJointTargets(const std::array<LegAngles, 4>& targets) {
  impl_->commands.setJointTargets(targets);
}

void BulletWorld::setExtensionTargets(const Morphology& morphology) {
  impl_->commands.setExtensionTargets(morphology);
}

void BulletWorld::setVoltage(double voltage_v) {
  impl_->config.voltage_v = voltage_v;
  impl_->commands.setVoltage(impl_->config.servos, voltage_v);
}

void BulletWorld::setTorqueEnabled(bool enabled) {
  impl_->commands.torque_enabled = enabled;
}

void BulletWorld::setServoSettings(int leg, int joint, const ServoSettings& settings) {
  impl_->commands.settings[std::size_t(leg)][std::size_t(joint)] = settings;
}

void BulletWorld::setBaseHeld(bool held) {
  impl_->multibody->setFixedBase(held);
  impl_->multibody->setBaseVel(btVector3(0, 0, 0));
  impl_->multibody->setBaseOmega(btVector3(0, 0, 0));
}

void BulletWorld::setBasePush(const Eigen::Vector3d& force_n) {
  impl_->base_push_n = force_n;
}

void BulletWorld::step() {
  Impl& d = *impl_;
  const double dt = d.config.time_step_s;
  if (d.config.servo_drive == ServoDrive::kJointTorque)
    d.chooseExplicitServos();
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      btMultiBodyJointMotor& motor = *d.motors[l * 3 + j];
      const int link = d.joint_link[l][j];
      const double speed = d.multibody->getJointVel(link);
      // The servo's own loop: a duty cycle proportional to the position error (outside the
      // backlash) drives its DC motor, tau = k_t (d V - k_e w) / R = (k_t k_e / R) (w* - w)
      // with w* = d V / k_e. The joint motor is that: it pushes towards the speed w* with at
      // most the motor's torque at the present speed, so it never pushes the wrong way and
      // cannot overshoot w* within a step (an implicit damper, stable at 250 Hz).
      const ServoSettings& settings = d.commands.settings[l][j];
      const bool driven = d.commands.driven(l, j);
      const ServoLoop::Output loop =
          d.commands.loops[l][j].advance(d.commands.targets[l][j], d.joint_sign[l][j], d.multibody->getJointPos(link),
                                settings, d.config.servo_backlash_rad, driven, dt);
      const double duty = loop.duty;
      const double target = loop.target_rad;
      const ServoModel& servo = d.commands.servos[j];
      // Torque off: the bridge is open, no drive and no back-EMF braking.
      const double max_torque = driven ? std::abs(servo.torqueNm(duty, speed)) : 0.0;
      d.state.joints[l][j].duty = duty;
      d.state.joints[l][j].trajectory_rad = loop.setpoint_rad;
      d.state.joints[l][j].max_torque_nm = max_torque;
      if (d.explicit_servo[l][j]) {
        // The same motor, explicit: its torque at the speed the step starts with, no row.
        const double torque = driven ? servo.torqueNm(duty, speed) : 0.0;
        d.joint_torque_nm[l][j] = torque;
        d.multibody->addJointTorque(link, btScalar(torque));
        motor.setMaxAppliedImpulse(0);  // no row
        continue;
      }
      motor.setMaxAppliedImpulse(btScalar(max_torque * dt));
      motor.setPositionTarget(btScalar(target), 0);
      motor.setVelocityTarget(btScalar(duty * servo.noLoadSpeedRadPerS()), 1);
      motor.setRhsClamp(btScalar(2.0 * servo.noLoadSpeedRadPerS()));
    }
  }
  // Extensions creep towards their goals at the actuators' speed.
  std::size_t m = 0;
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < 2; ++k) {
      if (d.extension_link[l][k] < 0) {
        continue;
      }
      const auto& leg = d.model->legs()[l];
      const Joint& joint =
          d.model->joints()[k == 0 ? leg.femur_extension_joint : leg.tibia_extension_joint];
      const double setpoint = d.commands.advanceExtension(l, k, joint.velocity, dt);
      btMultiBodyJointMotor& motor = *d.extension_motors[m++];
      motor.setPositionTarget(btScalar(d.extension_sign[l][k] * setpoint), btScalar(0.5));
      motor.setVelocityTarget(0, 1);
    }
  }
  if (!d.base_push_n.isZero()) {
    d.multibody->addBaseForce(btVector3(btScalar(d.base_push_n.x()), btScalar(d.base_push_n.y()),
                                        btScalar(d.base_push_n.z())));
  }
  d.world->stepSimulation(btScalar(dt), 0, btScalar(dt));
  d.world->getAnalyticsData(d.analytics);
  d.state.solver_iterations = 0;
  for (int i = 0; i < d.analytics.size(); ++i) {
    d.state.solver_iterations =
        std::max(d.state.solver_iterations, d.analytics[i].m_numIterationsUsed);
  }
  d.stepped = true;
  d.state.time_s += dt;
  d.readState();
}

void BulletWorld::Impl::readState() {
  const double dt = config.time_step_s;
  const Eigen::Quaterniond base_rotation = toEigen(multibody->getWorldToBaseRot()).inverse();
  const Eigen::Vector3d com = toEigen(multibody->getBasePos());
  state.base_com_m = com;
  state.base_pose = Eigen::Isometry3d::Identity();
  state.base_pose.linear() = base_rotation.toRotationMatrix();
  state.base_pose.translation() = com - state.base_pose.linear() * bodies[0].com_m;
  state.base_velocity_m_per_s = toEigen(multibody->getBaseVel());
  state.base_angular_velocity_rad_per_s = toEigen(multibody->getBaseOmega());

  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const int link = joint_link[l][j];
      JointReading& r = state.joints[l][j];
      r.position_rad = joint_sign[l][j] * multibody->getJointPos(link);
      r.velocity_rad_per_s = joint_sign[l][j] * multibody->getJointVel(link);
      // The motors' impulse buffers exist only once the solver has run.
      // A motor with no torque allowed creates no solver row and keeps its last impulse.
      if (explicit_servo[l][j]) {
        r.torque_nm = joint_sign[l][j] * joint_torque_nm[l][j];
      } else {
        r.torque_nm = stepped && r.max_torque_nm > 0.0
                          ? joint_sign[l][j] * motors[l * 3 + j]->getAppliedImpulse(0) / dt
                          : 0.0;
      }
    }
    for (int k = 0; k < 2; ++k) {
      const double value_m =
          extension_link[l][k] >= 0
              ? extension_sign[l][k] * multibody->getJointPos(extension_link[l][k])
              : commands.extension_setpoint_m[l][k];
      (k == 0 ? state.extensions[l].femur_mm : state.extensions[l].tibia_mm) = 1000.0 * value_m;
    }
    state.feet[l] = FootReading{};
  }

  // Contacts with the ground.
  state.body_on_ground = false;
  state.contact_points = 0;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const int a = manifold->getBody0()->getUserIndex();
    const int b = manifold->getBody1()->getUserIndex();
    if (a != kGroundUserIndex && b != kGroundUserIndex) {
      continue;
    }
    const int body = a == kGroundUserIndex ? b : a;
    const double sign = a == kGroundUserIndex ? -1.0 : 1.0;  // normal points from B to A
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > 0.001) {
        continue;
      }
      ++state.contact_points;
      if (body == 0) {
        state.body_on_ground = true;
      }
      for (int l = 0; l < 4; ++l) {
        if (foot_body[l] == body) {
          FootReading& foot = state.feet[l];
          foot.in_contact = true;
          const Eigen::Vector3d impulse =
              point.getAppliedImpulse() * toEigen(point.m_normalWorldOnB) +
              point.m_appliedImpulseLateral1 * toEigen(point.m_lateralFrictionDir1) +
              point.m_appliedImpulseLateral2 * toEigen(point.m_lateralFrictionDir2);
          foot.force_n += sign * impulse / dt;
        }
      }
    }
  }
}

const PhysicsState& BulletWorld::state() const {
  return impl_->state;
}
const SimConfig& BulletWorld::config() const {
  return impl_->config;
}

std::array<Eigen::Vector3d, 4> BulletWorld::footPositions() const {
  const Impl& d = *impl_;
  std::array<Eigen::Vector3d, 4> feet;
  for (int l = 0; l < 4; ++l) {
    const int b = d.foot_body[l];
    const btCollisionObject* collider =
        b == 0 ? d.multibody->getBaseCollider() : d.multibody->getLink(b - 1).m_collider;
    // The collider sits at the body's centre of mass; the foot link is a member of the body.
    const Eigen::Isometry3d body =
        toEigen(collider->getWorldTransform()) * Eigen::Translation3d(-d.bodies[b].com_m);
    const int foot_link = d.model->legs()[l].foot_link;
    for (const auto& [link, pose] : d.bodies[b].members) {
      if (link == foot_link) {
        feet[l] = body * pose.translation();
      }
    }
  }
  return feet;
}

const WorldGround& BulletWorld::ground() const {
  return impl_->ground;
}

SceneSnapshot BulletWorld::snapshot() const {
  const Impl& d = *impl_;
  SceneSnapshot scene;
  scene.time_s = d.state.time_s;
  scene.base_pose = d.state.base_pose;
  d.ground.describe(scene);

  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  d.multibody->forwardKinematics(world_to_local, local_origin);
  std::vector<Eigen::Isometry3d> body_pose(d.bodies.size());
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    const Eigen::Isometry3d com_pose =
        b == 0 ? d.state.base_pose * Eigen::Translation3d(d.bodies[0].com_m)
               : toEigen(d.multibody->getLink(static_cast<int>(b) - 1).m_cachedWorldTransform);
    body_pose[b] = com_pose * Eigen::Translation3d(-d.bodies[b].com_m);
  }
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    for (const auto& [link, pose] : d.bodies[b].members) {
      for (const Shape& shape : d.model->links()[link].visuals) {
        scene.shapes.push_back(SceneShape{shape.type, shape.size,
                                          body_pose[b] * pose * shape.origin, shape.rgba, link});
      }
    }
  }
  for (int i = 0; i < d.dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = d.dispatcher->getManifoldByIndexInternal(i);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() <= 0.001) {
        scene.contact_points.push_back(toEigen(manifold->getContactPoint(p).getPositionWorldOnB()));
      }
    }
  }
  return scene;
}

}  // namespace dyret
