#pragma once

#include "engine/model/dyret_servo_gains.h"
#include "engine/model/servo_spec.h"
#include "engine/model/supply_voltage.h"
#include "engine/sim/physics_engine.h"

namespace dyret {

/// How Bullet applies a servo's DC-motor torque (MuJoCo always uses its motor actuator with the
/// back-EMF as joint damping).
enum class ServoDrive {
  /// A velocity motor row in the constraint solver, solved with the contacts: implicit in the
  /// motor's back-EMF damping (the default).
  kSolverMotor,
  /// The motor's torque at this step's duty and speed as a joint torque, with no solver row (the
  /// servos' rows were most of a step's cost), for each servo whose damping is stable explicit
  /// at the step: b dt / (its joint's inertia) < 1, checked once a control period (at 250 Hz the
  /// coxa and femur). The others (the light tibia) stay solver rows.
  kJointTorque,
};

/// Physics and servo settings of a simulation. Plain values with in-class defaults.
struct SimConfig {
  /// The engine that steps the world: Bullet (the default) or MuJoCo, where the build has it.
  PhysicsEngine physics{PhysicsEngine::kBullet};
  /// Fixed physics step (s): 250 Hz, the measured choice (speed and stability within 0.5 % of a
  /// 4x finer step, see the README), five steps per 50 Hz control tick.
  double time_step_s{1.0 / 250.0};
  /// Most iterations of the constraint solver per step.
  int solver_iterations{10};
  /// The solver stops iterating once the squared residual of an iteration is at most this
  /// (0: always `solver_iterations`).
  double solver_residual_threshold{0.0};
  /// Start each step's contact and motor impulses from the last step's (Bullet's articulated
  /// warm starting, scaled by its default factor 0.85).
  bool solver_warm_start{false};
  ServoDrive servo_drive{ServoDrive::kSolverMotor};
  /// Rate of new foot targets from the gait controller, as on the robot (Hz).
  double control_rate_hz{50.0};
  /// The Dynamixel's position P gain (control table 84), by default as the robot's hardware node
  /// writes it since 2018-06: 1024 at the coxa, 844 at femur and tibia (model/dyret_servo_gains.h);
  /// a robot revision sets its own. The torque a servo gives is its DC motor's at the duty
  /// P / 128 x error (pulses) / 885 and its speed (ServoModel), so stiffness and strength both
  /// follow the supply voltage.
  double servo_p_gain_coxa{double(kCoxaGains.p)};
  double servo_p_gain_femur{double(kFemurTibiaGains.p)};
  double servo_p_gain_tibia{double(kFemurTibiaGains.p)};
  /// The P gain of a leg's joint 0 (coxa), 1 (femur) or 2 (tibia).
  double servoPGain(int joint_in_leg) const {
    return joint_in_leg == 0 ? servo_p_gain_coxa
                             : (joint_in_leg == 1 ? servo_p_gain_femur : servo_p_gain_tibia);
  }
  /// Gear backlash (rad): a dead band of this width around the goal in which the motor gives no
  /// torque. A calibration parameter (the datasheets give 0.33 degree for a new MX; a worn gear
  /// train has more).
  double servo_backlash_rad{0.0};
  /// Coulomb friction of a servo's gear train at its output shaft (N m): the joint sticks until
  /// the torque on it exceeds this, and slides against it, with the motor driven or not. A
  /// calibration parameter: the datasheets give none, so it is 0 unless a calibration sets it.
  double servo_friction_nm{0.0};
  /// The servos' rotors, seen through their gears, as inertia of the joints they turn
  /// (ServoSpec::rotor_inertia_kg_m2, 0.012 kg m^2 on an MX-64: three times a tibia's own). Off
  /// by default, since the tables and calibrations of the README were measured without it; on,
  /// the walks converge with the time step far better (a light tibia against the motor's stiff
  /// damping is what a 4 ms step resolves worst), but walk further from P2's measured speeds.
  /// MuJoCo: the joint's armature. Bullet has none, so there it is added to the turned link's
  /// inertia about the joint axis, which also adds it to that link's rotation with its parent.
  bool servo_rotor_inertia{false};
  /// Servo supply voltage (V), 10-16.
  double voltage_v{kNominalSupplyV};
  /// The servo of each joint of a leg (coxa, femur, tibia): the robot revision's.
  LegServos servos{kDyret2019Servos};
  /// Which links collide with the ground: the feet and the body plate only (fast), or all.
  bool all_links_collide{false};
  /// Leg extensions as prismatic joints that move at the model's velocity limit (live
  /// simulation); otherwise they are set instantly by building the legs at their length.
  bool extensions_as_joints{false};
  double imu_rate_hz{100.0};
  /// Standard deviation of the Gaussian noise on every IMU channel (rad, rad/s, m/s^2).
  double imu_noise_sigma{0.01745};
  double mocap_rate_hz{100.0};
  /// Standard deviation of the motion-capture position noise (m).
  double mocap_noise_m{0.0};
};

}  // namespace dyret
