#include "engine/sim/imu_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dyret {
namespace {

TEST(ImuModel, AtRestReadsGravityUp) {
  ImuModel imu(0.0, 1);
  const ImuSample s = imu.sample(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.01,
                                 Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.linear_acceleration_m_per_s2.z(), 9.81, 1e-12);
  EXPECT_NEAR(s.linear_acceleration_m_per_s2.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.attitude.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.attitude.pitch_rad, 0.0, 1e-12);
}

TEST(ImuModel, ReadsInTheBodyFrameWithXsensEulerAngles) {
  ImuModel imu(0.0, 1);
  // Nose up by 0.2 rad: a turn about the body's x (right) axis, which is the Xsens' roll.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ImuSample s = imu.sample(0.0, r, Eigen::Vector3d::Zero(), 0.01, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR(s.attitude.roll_rad, 0.2, 1e-12);
  EXPECT_NEAR(s.attitude.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.angular_velocity_rad_per_s.x(), 0.5, 1e-12);
  // With the nose up the forward axis points partly up: the accelerometer reads +g sin 0.2 on y.
  EXPECT_NEAR(s.linear_acceleration_m_per_s2.y(), 9.81 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(tiltOf(r), 0.2, 1e-12);
  // Leaning right (about the forward y axis) is the Xsens' pitch; up then has -x in the body.
  const Eigen::Matrix3d leaned =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const ImuSample t = imu.sample(0.0, leaned, Eigen::Vector3d::Zero(), 0.01, Eigen::Vector3d::Zero());
  EXPECT_NEAR(t.attitude.pitch_rad, 0.3, 1e-12);
  EXPECT_NEAR(t.attitude.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(t.linear_acceleration_m_per_s2.x(), -9.81 * std::sin(0.3), 1e-9);
}

// The Xsens convention read off its definition, not off the model: Euler Z-Y-X of the sensor
// frame, so at rest the specific force is g (-sin pitch, sin roll cos pitch, cos roll cos pitch).
// For random attitudes the reported angles must agree with the reported gravity and rebuild the
// body's orientation.
TEST(ImuModel, EulerAnglesAgreeWithGravityAndOrientationForRandomAttitudes) {
  ImuModel imu(0.0, 1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> tilt(-1.2, 1.2), heading(-3.1, 3.1);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(heading(rng), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d(tilt(rng), tilt(rng), 1.0).normalized()))
            .toRotationMatrix();
    const ImuSample s = imu.sample(0.0, r, Eigen::Vector3d::Zero(), 0.01, Eigen::Vector3d::Zero());
    const Eigen::Vector3d f = s.linear_acceleration_m_per_s2;
    ASSERT_NEAR(s.attitude.roll_rad, std::atan2(f.y(), f.z()), 1e-9) << i;
    ASSERT_NEAR(s.attitude.pitch_rad, std::asin(-f.x() / f.norm()), 1e-9) << i;
    ASSERT_TRUE(rotationOf(s.attitude).isApprox(r, 1e-9)) << i;
  }
}

TEST(ImuModel, NoiseIsSeededAndHasTheRequestedSpread) {
  ImuModel a(0.01745, 3), b(0.01745, 3), c(0.01745, 4);
  double sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto sa = a.sample(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.01,
                             Eigen::Vector3d::Zero());
    const auto sb = b.sample(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.01,
                             Eigen::Vector3d::Zero());
    const auto sc = c.sample(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.01,
                             Eigen::Vector3d::Zero());
    ASSERT_EQ(sa.attitude.roll_rad, sb.attitude.roll_rad);
    if (i == 0) {
      EXPECT_NE(sa.attitude.roll_rad, sc.attitude.roll_rad);
    }
    sum_sq += sa.attitude.roll_rad * sa.attitude.roll_rad;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01745, 0.0005);
}

}  // namespace
}  // namespace dyret
