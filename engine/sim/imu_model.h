#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

namespace dyret {

/// An IMU's attitude as the Xsens reports it: Euler angles of the sensor frame in the world
/// (ENU), Z-Y-X order, R = Rz(yaw) * Ry(pitch) * Rx(roll), in rad. Roll is about the sensor's x
/// axis and pitch about its y axis. DyRET's IMU sits square on the body, so its sensor frame is
/// the body frame (x right, y forward, z up): roll tips the nose up or down, pitch leans the body
/// sideways. At rest the specific force it reads is g * (-sin pitch, sin roll cos pitch,
/// cos roll cos pitch).
struct Attitude {
  double roll_rad{0.0};
  double pitch_rad{0.0};
  double yaw_rad{0.0};
};

/// Attitude of a body frame (x right, y forward, z up) in the world.
Attitude attitudeOf(const Eigen::Matrix3d& rotation);
/// The rotation an attitude stands for: Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationOf(const Attitude& attitude);
/// Angle between the body's up axis and the world's (rad): 0 upright, pi/2 on its side.
double tiltOf(const Eigen::Matrix3d& rotation);
/// The same angle from an IMU's roll and pitch (the Xsens' Euler angles): acos(cos r cos p).
double tiltOf(const Attitude& attitude);

/// One IMU reading, body frame, like the robot's Xsens: specific force (gravity included, so an
/// IMU at rest reads +9.81 m/s^2 up), angular velocity, attitude.
struct ImuSample {
  double time_s{0.0};
  Eigen::Vector3d linear_acceleration_m_per_s2{Eigen::Vector3d::Zero()};
  Eigen::Vector3d angular_velocity_rad_per_s{Eigen::Vector3d::Zero()};
  Attitude attitude;
};

/// Turns the true base motion into noisy IMU samples; the noise comes from its own seeded
/// generator, so it never changes the physics.
class ImuModel {
 public:
  ImuModel(double noise_sigma, std::uint64_t seed) : sigma_(noise_sigma), rng_(seed) {}

  /// @param velocity_change_m_per_s change of the base's world velocity since the last sample
  /// @param interval_s time since the last sample
  ImuSample sample(double time_s, const Eigen::Matrix3d& base_rotation,
                   const Eigen::Vector3d& velocity_change_m_per_s, double interval_s,
                   const Eigen::Vector3d& angular_velocity_world);

 private:
  double noise() { return sigma_ > 0.0 ? sigma_ * normal_(rng_) : 0.0; }
  double sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace dyret
