// The emulated MTi against the Xsens protocol documents (hardware-protocols.md §4) and the start-up
// of the driver the robot ran (ethzasl_xsens_driver mtdevice.py): the device requests answered,
// the output configuration honoured and echoed, MTData2 carrying exactly what was configured.
// Request bytes are the documents' or built by their checksum rule with a separate script; the
// host's reading of an MTData2 is checked on the documents' worked example.
#include "engine/hw/emulated_imu.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "engine/hw/imu_client.h"

namespace dyret::hw {
namespace {

using namespace xsens;

Message messageOf(const char* hex) {
  MessageParser parser;
  parser.feed(fromHex(hex));
  auto m = parser.next();
  EXPECT_TRUE(m.has_value()) << hex;
  return m.value_or(Message{});
}

Message answerTo(EmulatedImu& imu, const char* hex) {
  MessageParser parser;
  parser.feed(imu.handle(messageOf(hex)));
  auto m = parser.next();
  EXPECT_TRUE(m.has_value()) << "no answer to " << hex;
  return m.value_or(Message{});
}

std::uint32_t be32At(const Bytes& d, std::size_t o) {
  return std::uint32_t(d[o]) << 24 | std::uint32_t(d[o + 1]) << 16 | std::uint32_t(d[o + 2]) << 8 |
         d[o + 3];
}

TEST(EmulatedImu, TheRobotsDriverStartUpIsAnswered) {
  EmulatedImu imu(100.0);
  EXPECT_EQ(imu.handle(messageOf("FA FF 30 00 D1")), fromHex("FA FF 31 00 D0"));  // GoToConfig
  // ReqConfiguration: the legacy Configuration, 118 bytes as mtdevice.py unpacks it
  // ('!IHHHHI8s8s32x32xHIHHI8x'): master ID, period, ..., number of devices, device ID, ...
  const Message config = answerTo(imu, "FA FF 0C 00 F5");
  ASSERT_EQ(config.mid, 0x0D);
  ASSERT_EQ(config.data.size(), 118U);
  EXPECT_EQ(be32At(config.data, 0), EmulatedImu::kDeviceId);
  EXPECT_EQ(be16(&config.data[4]), 1152);  // 115200 / 100 Hz
  EXPECT_EQ(be16(&config.data[96]), 1);    // one device
  EXPECT_EQ(be32At(config.data, 98), EmulatedImu::kDeviceId);
  // ReqFWRev: major, minor, revision; ReqProductCode: text; ReqDID: 4 bytes.
  const Message fw = answerTo(imu, "FA FF 12 00 EF");
  EXPECT_EQ(fw.mid, 0x13);
  EXPECT_EQ(fw.data.size(), 3U);
  const Message code = answerTo(imu, "FA FF 1C 00 E5");
  EXPECT_EQ(code.mid, 0x1D);
  EXPECT_EQ(std::string(code.data.begin(), code.data.end()).rfind("MTi-30", 0), 0U);
  const Message id = answerTo(imu, "FA FF 00 00 01");
  EXPECT_EQ(id.mid, 0x01);
  EXPECT_EQ(be32At(id.data, 0), EmulatedImu::kDeviceId);
  EXPECT_EQ(imu.handle(messageOf("FA FF 10 00 F1")), fromHex("FA FF 11 00 F0"));  // measure
}

TEST(EmulatedImu, TheOutputConfigurationIsAppliedEchoedAndStreamed) {
  EmulatedImu imu(100.0);
  imu.handle(messageOf("FA FF 30 00 D1"));
  // The documents' IMU-node configuration: counter, time, quaternion, acceleration and rate of
  // turn at 100 Hz, status word. The Ack echoes it (MID C1).
  EXPECT_EQ(imu.handle(messageOf("FA FF C0 18 10 20 FF FF 10 60 FF FF 20 10 00 64 40 20 00 64 80 "
                                 "20 00 64 E0 20 FF FF 33")),
            fromHex("FA FF C1 18 10 20 FF FF 10 60 FF FF 20 10 00 64 40 20 00 64 80 20 00 64 E0 "
                    "20 FF FF 32"));
  // ReqOutputConfiguration (no data) gives it back.
  EXPECT_EQ(imu.handle(messageOf("FA FF C0 00 41")),
            fromHex("FA FF C1 18 10 20 FF FF 10 60 FF FF 20 10 00 64 40 20 00 64 80 20 00 64 E0 "
                    "20 FF FF 32"));
  imu.handle(messageOf("FA FF 10 00 F1"));
  ImuSample s;
  s.time_s = 1.25;
  s.attitude = {0.1, -0.2, 0.3};
  s.linear_acceleration_m_per_s2 = {0.5, -0.25, 9.75};
  MessageParser parser;
  parser.feed(imu.sample(s));
  const auto m = parser.next();
  ASSERT_TRUE(m.has_value());
  const auto d = parseMtData2(m->data);
  ASSERT_TRUE(d.has_value());
  EXPECT_FALSE(d->euler_deg[0].has_value());  // not asked for
  ASSERT_TRUE(d->quaternion[0].has_value());
  EXPECT_EQ(*d->sample_time_fine, 12500U);
  EXPECT_NEAR(*d->acceleration[2], 9.75, 1e-6);
  // The quaternion is the attitude's rotation, Z-Y-X: q = qz(yaw) qy(pitch) qx(roll).
  const Eigen::Quaterniond expected =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(std::abs(*d->quaternion[0] * expected.w() + *d->quaternion[1] * expected.x() +
                       *d->quaternion[2] * expected.y() + *d->quaternion[3] * expected.z()),
              1.0, 1e-6);
  // The host reads the same attitude off the quaternion.
  const ImuSample back = imuSampleOf(*d);
  EXPECT_NEAR(back.attitude.roll_rad, 0.1, 1e-6);
  EXPECT_NEAR(back.attitude.pitch_rad, -0.2, 1e-6);
  EXPECT_NEAR(back.attitude.yaw_rad, 0.3, 1e-6);
}

// Over the wire, for random body attitudes: the Euler angles the emulated MTi sends agree with
// the gravity it sends, by the Xsens convention (roll = atan2(ay, az), pitch = asin(-ax / g)),
// and rebuild the body's orientation. float32 on the wire: a 1e-5 rad tolerance.
TEST(EmulatedImu, SentEulerAnglesAgreeWithSentGravityForRandomAttitudes) {
  EmulatedImu imu(100.0);
  imu.handle(messageOf("FA FF 30 00 D1"));
  imu.handle(messageOf("FA FF C0 08 20 30 00 64 40 20 00 64 C1"));  // Euler, acceleration
  imu.handle(messageOf("FA FF 10 00 F1"));
  ImuModel model(0.0, 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> tilt(-1.2, 1.2), heading(-3.1, 3.1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d body =
        (Eigen::AngleAxisd(heading(rng), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d(tilt(rng), tilt(rng), 1.0).normalized()))
            .toRotationMatrix();
    const ImuSample at_rest =
        model.sample(0.01 * i, body, Eigen::Vector3d::Zero(), 0.01, Eigen::Vector3d::Zero());
    MessageParser parser;
    parser.feed(imu.sample(at_rest));
    const auto m = parser.next();
    ASSERT_TRUE(m.has_value());
    const auto d = parseMtData2(m->data);
    ASSERT_TRUE(d.has_value() && d->euler_deg[0] && d->acceleration[0]);
    constexpr double kRad = std::numbers::pi / 180.0;
    const double roll = *d->euler_deg[0] * kRad, pitch = *d->euler_deg[1] * kRad;
    const double ax = *d->acceleration[0], ay = *d->acceleration[1], az = *d->acceleration[2];
    ASSERT_NEAR(roll, std::atan2(ay, az), 1e-5) << i;
    ASSERT_NEAR(pitch, std::asin(-ax / std::sqrt(ax * ax + ay * ay + az * az)), 1e-5) << i;
    const Attitude sent{roll, pitch, *d->euler_deg[2] * kRad};
    ASSERT_TRUE(rotationOf(sent).isApprox(body, 1e-5)) << i;
  }
}

TEST(EmulatedImu, ALowerRateIsRoundedAndHonoured) {
  EmulatedImu imu(100.0);
  imu.handle(messageOf("FA FF 30 00 D1"));
  // Counter with every message, Euler angles at 50 Hz: echoed as applied.
  EXPECT_EQ(imu.handle(messageOf("FA FF C0 08 10 20 FF FF 20 30 00 32 89")),
            fromHex("FA FF C1 08 10 20 FF FF 20 30 00 32 88"));
  imu.handle(messageOf("FA FF 10 00 F1"));
  int messages = 0;
  for (int i = 0; i < 10; ++i)
    messages += imu.sample(ImuSample{}).empty() ? 0 : 1;
  EXPECT_EQ(messages, 5);
}

TEST(EmulatedImu, SettingsOutsideConfigAndUnknownMessagesAreRefused) {
  EmulatedImu imu(100.0);  // measuring after power-up
  const Message refused = answerTo(imu, "FA FF C0 08 10 20 FF FF 20 30 00 32 89");
  EXPECT_EQ(refused.mid, 0x42);
  EXPECT_EQ(refused.data, Bytes{0x04});
  imu.handle(messageOf("FA FF 30 00 D1"));
  EXPECT_EQ(answerTo(imu, "FA FF 7F 00 82").mid, 0x42);
}

TEST(ImuClient, TheDocumentsEulerExampleIsReadInTheXsensConvention) {
  // MTData2 with counter 1234, roll 1.5, pitch -2.25, yaw 90 deg and acceleration
  // (0.5, -0.25, 9.8125) (hardware-protocols.md §4.5).
  const Message m = messageOf(
      "FA FF 36 23 10 20 02 04 D2 20 30 0C 3F C0 00 00 C0 10 00 00 42 B4 00 00 40 20 0C 3F 00 00 "
      "00 BE 80 00 00 41 1D 00 00 38");
  const auto d = parseMtData2(m.data);
  ASSERT_TRUE(d.has_value());
  const ImuSample s = imuSampleOf(*d);
  constexpr double kRad = std::numbers::pi / 180.0;
  EXPECT_NEAR(s.attitude.roll_rad, 1.5 * kRad, 1e-9);
  EXPECT_NEAR(s.attitude.pitch_rad, -2.25 * kRad, 1e-9);
  EXPECT_NEAR(s.attitude.yaw_rad, 90.0 * kRad, 1e-9);
  // The angles stand for Rz(yaw) Ry(pitch) Rx(roll): the world's up seen from the sensor is
  // (-sin p, sin r cos p, cos r cos p).
  const Eigen::Vector3d up = rotationOf(s.attitude).transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(up.x(), -std::sin(-2.25 * kRad), 1e-9);
  EXPECT_NEAR(up.y(), std::sin(1.5 * kRad) * std::cos(-2.25 * kRad), 1e-9);
}

}  // namespace
}  // namespace dyret::hw
