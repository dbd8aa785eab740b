#include "engine/sim/imu_model.h"

#include <gtest/gtest.h>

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

TEST(ImuModel, ReadsInTheBodyFrame) {
  ImuModel imu(0.0, 1);
  // Pitched nose-up by 0.2 rad (about the lateral x axis).
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ImuSample s = imu.sample(0.0, r, Eigen::Vector3d::Zero(), 0.01, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR(s.attitude.pitch_rad, 0.2, 1e-12);
  EXPECT_NEAR(s.attitude.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.angular_velocity_rad_per_s.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.linear_acceleration_m_per_s2.norm(), 9.81, 1e-9);
  EXPECT_NEAR(tiltOf(r), 0.2, 1e-12);
  const Eigen::Matrix3d rolled =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(std::abs(attitudeOf(rolled).roll_rad), 0.3, 1e-12);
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
