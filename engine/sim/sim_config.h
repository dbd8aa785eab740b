#pragma once

#include "engine/model/servo_spec.h"
#include "engine/model/supply_voltage.h"

namespace dyret {

/// Physics and servo settings of a simulation. Plain values with in-class defaults.
struct SimConfig {
  /// Fixed physics step (s): 250 Hz, the measured choice (speed and stability within 0.5 % of a
  /// 4x finer step, see the README), five steps per 50 Hz control tick.
  double time_step_s{1.0 / 250.0};
  int solver_iterations{10};
  /// Rate of new foot targets from the gait controller, as on the robot (Hz).
  double control_rate_hz{50.0};
  /// Servo position loop: the velocity it commands is gain * error, capped at the no-load speed;
  /// the torque to reach it is limited by the torque-speed line. Per second, so the servo behaves
  /// the same at any time step.
  double servo_position_gain_per_s{60.0};
  /// The torque a servo may use grows with its position error (N m per rad) from a small
  /// holding torque, as a Dynamixel's PWM is proportional to the error (P gain about 850/128:
  /// roughly 50 N m/rad on an MX-106), up to its torque-speed line.
  double servo_stiffness_nm_per_rad{50.0};
  double servo_holding_torque_nm{0.2};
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
