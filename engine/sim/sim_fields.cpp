#include "engine/sim/sim_fields.h"

namespace dyret {

const ConfigFields<SimConfig>& simFields() {
  using S = SimConfig;
  static const ConfigFields<SimConfig> fields = {
      choiceField("physics", "Physics engine", &S::physics,
                  {{PhysicsEngine::kBullet, physicsEngineName(PhysicsEngine::kBullet)},
                   {PhysicsEngine::kMujoco, physicsEngineName(PhysicsEngine::kMujoco)}}),
      numberField("time_step_s", "Physics time step", "s", 1e-4, 0.01, 5, &S::time_step_s),
      integerField("solver_iterations", "Solver iterations", 1, 1000, &S::solver_iterations),
      numberField("solver_residual_threshold", "Solver residual for an early stop", "", 0.0, 1.0, 9,
                  &S::solver_residual_threshold),
      flagField("solver_warm_start", "Solver warm start", &S::solver_warm_start),
      choiceField("servo_drive", "Servo drive (Bullet)", &S::servo_drive,
                  {{ServoDrive::kSolverMotor, "motor"}, {ServoDrive::kJointTorque, "torque"}}),
      numberField("control_rate_hz", "Control rate", "Hz", 10.0, 1000.0, 1, &S::control_rate_hz),
      numberField("servo_p_gain_coxa", "Coxa servo P gain", "", 0.0, 16383.0, 0,
                  &S::servo_p_gain_coxa),
      numberField("servo_p_gain_femur", "Femur servo P gain", "", 0.0, 16383.0, 0,
                  &S::servo_p_gain_femur),
      numberField("servo_p_gain_tibia", "Tibia servo P gain", "", 0.0, 16383.0, 0,
                  &S::servo_p_gain_tibia),
      numberField("servo_backlash_rad", "Servo backlash", "rad", 0.0, 0.1, 4,
                  &S::servo_backlash_rad),
      numberField("servo_friction_nm", "Servo gear friction", "N m", 0.0, 5.0, 3,
                  &S::servo_friction_nm),
      flagField("servo_rotor_inertia", "Servo rotor inertia", &S::servo_rotor_inertia),
      flagField("all_links_collide", "All links collide", &S::all_links_collide),
      numberField("imu_rate_hz", "IMU rate", "Hz", 1.0, 1000.0, 1, &S::imu_rate_hz),
      numberField("imu_noise_sigma", "IMU noise (sd)", "", 0.0, 1.0, 5, &S::imu_noise_sigma),
      numberField("mocap_rate_hz", "Motion-capture rate", "Hz", 1.0, 1000.0, 1, &S::mocap_rate_hz),
      numberField("mocap_noise_m", "Motion-capture noise (sd)", "m", 0.0, 0.1, 4,
                  &S::mocap_noise_m),
  };
  return fields;
}

}  // namespace dyret
