#include "engine/sim/sensor_suite.h"

namespace dyret {

SensorSuite::SensorSuite(const SimConfig& config, std::uint64_t noise_seed)
    : config_(config),
      servos_{servoModels(config.servos, config.voltage_v)},
      imu_(config.imu_noise_sigma, noise_seed),
      mocap_rng_(noise_seed ^ 0x9e3779b97f4a7c15ULL) {
  for (auto& leg : temperatures_c_) {
    leg.fill(25.0);
  }
}

void SensorSuite::setVoltage(double voltage_v) {
  config_.voltage_v = voltage_v;
  servos_ = servoModels(config_.servos, voltage_v);
}

void SensorSuite::clearRecording() {
  imu_samples_.clear();
  mocap_samples_.clear();
}

void SensorSuite::update(const PhysicsState& state) {
  const double dt = config_.time_step_s;
  // Servo power, energy and heat.
  power_w_ = 0.0;
  for (int l = 0; l < 4; ++l) {
    for (int j = 0; j < 3; ++j) {
      const ServoModel& servo = servos_[j];
      const JointReading& joint = state.joints[l][j];
      power_w_ += servo.electricalPowerW(joint.torque_nm, joint.duty);
      // Copper losses come from the motor current, not the supply's.
      thermal_[l][j].advance(servo.motorCurrentA(joint.torque_nm), servo.motor().resistance_ohm,
                             dt);
      temperatures_c_[l][j] = thermal_[l][j].temperatureC();
    }
  }
  energy_j_ += power_w_ * dt;

  // IMU and motion capture at their own rates (a tiny margin keeps float time from skipping).
  const double t = state.time_s;
  if (t + 1e-9 >= next_imu_s_) {
    last_imu_ =
        imu_.sample(t, state.base_pose.linear(), state.base_velocity_m_per_s - last_imu_velocity_,
                    t - last_imu_time_s_, state.base_angular_velocity_rad_per_s);
    last_imu_velocity_ = state.base_velocity_m_per_s;
    last_imu_time_s_ = t;
    next_imu_s_ += 1.0 / config_.imu_rate_hz;
    if (recording_) {
      imu_samples_.push_back(last_imu_);
    }
  }
  if (t + 1e-9 >= next_mocap_s_) {
    last_mocap_.time_s = t;
    last_mocap_.position_m = state.base_pose.translation();
    if (config_.mocap_noise_m > 0.0) {
      for (int i = 0; i < 3; ++i) {
        last_mocap_.position_m[i] += config_.mocap_noise_m * normal_(mocap_rng_);
      }
    }
    next_mocap_s_ += 1.0 / config_.mocap_rate_hz;
    if (recording_) {
      mocap_samples_.push_back(last_mocap_);
    }
  }
}

}  // namespace dyret
