#include "engine/hw/imu_client.h"

#include <chrono>
#include <cstdio>
#include <numbers>

#include "engine/core/error.h"

namespace dyret::hw {

using namespace xsens;

ImuSample imuSampleOf(const ImuData& d) {
  ImuSample s;
  s.time_s = d.sample_time_fine ? *d.sample_time_fine * 1e-4 : 0.0;
  constexpr double kRad = std::numbers::pi / 180.0;
  if (d.euler_deg[0] && d.euler_deg[1] && d.euler_deg[2]) {
    s.attitude = {*d.euler_deg[0] * kRad, *d.euler_deg[1] * kRad, *d.euler_deg[2] * kRad};
  } else if (d.quaternion[0] && d.quaternion[1] && d.quaternion[2] && d.quaternion[3]) {
    // q rotates the sensor frame into ENU.
    const Eigen::Quaterniond q(*d.quaternion[0], *d.quaternion[1], *d.quaternion[2],
                               *d.quaternion[3]);
    s.attitude = attitudeOf(q.normalized().toRotationMatrix());
  }
  for (int i = 0; i < 3; ++i) {
    if (d.acceleration[i])
      s.linear_acceleration_m_per_s2[i] = *d.acceleration[i];
    if (d.rate_of_turn[i])
      s.angular_velocity_rad_per_s[i] = *d.rate_of_turn[i];
  }
  return s;
}

void ImuClient::request(std::uint8_t mid, const Bytes& data, std::uint8_t ack, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  auto next_send = std::chrono::steady_clock::now();
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      throw HardwareError(link_.description() + ": the IMU did not acknowledge message 0x" +
                          (mid < 16 ? "0" : "") +
                          [mid] {
                            char hex[3];
                            std::snprintf(hex, sizeof hex, "%X", mid);
                            return std::string(hex);
                          }() +
                          " within " + std::to_string(timeout_ms) + " ms");
    }
    // GoToConfig may need repeating while data streams in.
    if (now >= next_send) {
      link_.write(encodeMessage(mid, data));
      next_send = now + std::chrono::milliseconds(200);
    }
    Bytes incoming;
    link_.read(incoming, 20);
    parser_.feed(incoming);
    while (auto m = parser_.next()) {
      if (m->mid == ack) {
        return;
      }
      if (m->mid == kError) {
        throw HardwareError(link_.description() + ": the IMU refused message: error code " +
                            std::to_string(m->data.empty() ? 0 : m->data[0]));
      }
    }
  }
}

void ImuClient::configure(std::uint16_t rate_hz, int timeout_ms) {
  request(kGoToConfig, {}, kGoToConfigAck, timeout_ms);
  request(kSetOutputConfiguration, outputConfiguration(rate_hz), kSetOutputConfigurationAck,
          timeout_ms);
  request(kGoToMeasurement, {}, kGoToMeasurementAck, timeout_ms);
}

std::vector<ImuData> ImuClient::poll(int timeout_ms) {
  Bytes incoming;
  link_.read(incoming, timeout_ms);
  parser_.feed(incoming);
  std::vector<ImuData> samples;
  while (auto m = parser_.next()) {
    if (m->mid != kMtData2) {
      continue;
    }
    if (auto d = parseMtData2(m->data)) {
      samples.push_back(*d);  // a malformed MTData2 is skipped, as the robot's driver does
    }
  }
  return samples;
}

}  // namespace dyret::hw
