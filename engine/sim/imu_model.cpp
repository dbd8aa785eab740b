#include "engine/sim/imu_model.h"

#include <algorithm>
#include <cmath>

namespace dyret {

Attitude attitudeOf(const Eigen::Matrix3d& r) {
  // The Z-Y-X decomposition; the bottom row is the world's up axis in the body frame, which is
  // what an accelerometer at rest measures.
  Attitude a;
  a.roll_rad = std::atan2(r(2, 1), r(2, 2));
  a.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  a.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  return a;
}

Eigen::Matrix3d rotationOf(const Attitude& a) {
  return (Eigen::AngleAxisd(a.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double tiltOf(const Eigen::Matrix3d& rotation) {
  return std::acos(std::clamp(rotation(2, 2), -1.0, 1.0));
}

double tiltOf(const Attitude& attitude) {
  return std::acos(
      std::clamp(std::cos(attitude.roll_rad) * std::cos(attitude.pitch_rad), -1.0, 1.0));
}

ImuSample ImuModel::sample(double time_s, const Eigen::Matrix3d& base_rotation,
                           const Eigen::Vector3d& velocity_change_m_per_s, double interval_s,
                           const Eigen::Vector3d& angular_velocity_world) {
  ImuSample s;
  s.time_s = time_s;
  const Eigen::Vector3d acceleration = interval_s > 0.0
                                           ? Eigen::Vector3d(velocity_change_m_per_s / interval_s)
                                           : Eigen::Vector3d::Zero();
  const Eigen::Vector3d specific_force = acceleration - Eigen::Vector3d(0, 0, -9.81);
  const Eigen::Matrix3d to_body = base_rotation.transpose();
  s.linear_acceleration_m_per_s2 = to_body * specific_force;
  s.angular_velocity_rad_per_s = to_body * angular_velocity_world;
  s.attitude = attitudeOf(base_rotation);
  for (int i = 0; i < 3; ++i) {
    s.linear_acceleration_m_per_s2[i] += noise();
    s.angular_velocity_rad_per_s[i] += noise();
  }
  s.attitude.roll_rad += noise();
  s.attitude.pitch_rad += noise();
  s.attitude.yaw_rad += noise();
  return s;
}

}  // namespace dyret
