#include "engine/hw/emulated_imu.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace dyret::hw {

using namespace xsens;

namespace {

/// Xbus error codes (hardware-protocols.md §4.2).
constexpr std::uint8_t kInvalidMessage = 0x04;

bool isTimeOrStatus(std::uint16_t id) {
  const std::uint16_t group = id & 0xF800;
  return group == 0x1000 || group == 0xE000;
}

/// The outputs the emulated MTi-30 gives (any precision, ENU only; no rotation matrix, whose
/// element order the sources leave open).
bool supported(std::uint16_t id) {
  const std::uint16_t kind = id & 0xFFF0;
  const bool enu = (id & 0x000C) == 0;
  switch (kind) {
    case kPacketCounter:
    case kSampleTimeFine:
    case kStatusWord:
      return (id & 0x000F) == 0;
    case kQuaternion:
    case kEulerAngles:
    case kAcceleration:
    case kFreeAcceleration:
    case kRateOfTurn:
      return enu;
    default:
      return false;
  }
}

void putValue(Bytes& out, double v, int precision) {
  switch (precision) {
    case 0:
      putBeFloat(out, float(v));
      break;
    case 1:
      putBe32(out, std::uint32_t(std::int32_t(std::lround(v * double(1 << 20)))));
      break;
    case 2: {
      // A 32-bit fraction, then a 16-bit signed integer part: the 48-bit number / 2^32.
      const auto fixed = std::int64_t(std::llround(v * 4294967296.0));
      putBe32(out, std::uint32_t(std::uint64_t(fixed) & 0xFFFFFFFFU));
      putBe16(out, std::uint16_t(std::uint64_t(fixed >> 32) & 0xFFFFU));
      break;
    }
    default: {
      std::uint64_t bits;
      static_assert(sizeof bits == sizeof v);
      std::memcpy(&bits, &v, sizeof bits);
      putBe32(out, std::uint32_t(bits >> 32));
      putBe32(out, std::uint32_t(bits));
    }
  }
}

void putPacket(Bytes& out, std::uint16_t id, const std::vector<double>& values) {
  const int precision = id & 0x3;
  const std::size_t width = precision == 2 ? 6 : precision == 3 ? 8 : 4;
  putBe16(out, id);
  out.push_back(std::uint8_t(width * values.size()));
  for (double v : values)
    putValue(out, v, precision);
}

}  // namespace

EmulatedImu::EmulatedImu(double sample_rate_hz) : sample_rate_hz_(sample_rate_hz) {
  // What a factory MTi streams: counter, time and orientation as a quaternion at 100 Hz.
  applyOutputConfiguration(fromHex("1020FFFF1060FFFF20100064E020FFFF"));
}

Bytes EmulatedImu::applyOutputConfiguration(const Bytes& requested) {
  std::vector<Output> applied;
  for (std::size_t o = 0; o + 4 <= requested.size() && applied.size() < 32; o += 4) {
    const std::uint16_t id = be16(&requested[o]);
    const std::uint16_t rate = be16(&requested[o + 2]);
    if (!supported(id))
      continue;  // left out of the echo: the Ack lists what was applied
    Output out{id, 0xFFFF, 1};
    if (!isTimeOrStatus(id)) {
      // Rounded to a divisor of the sample rate; 0xFFFF or 0 is the highest rate.
      const double want = rate == 0xFFFF || rate == 0 ? sample_rate_hz_ : double(rate);
      out.every_nth_sample = std::max(1, int(std::lround(sample_rate_hz_ / want)));
      out.rate_hz = std::uint16_t(std::lround(sample_rate_hz_ / out.every_nth_sample));
    }
    applied.push_back(out);
  }
  outputs_ = applied;
  return outputConfigurationBytes();
}

Bytes EmulatedImu::outputConfigurationBytes() const {
  Bytes out;
  for (const Output& o : outputs_) {
    putBe16(out, o.id);
    putBe16(out, o.rate_hz);
  }
  return out;
}

Bytes EmulatedImu::configurationReply() const {
  // The legacy Configuration layout (118 bytes, as the robot's driver unpacks it): master ID,
  // sampling period (1/115200 s), skip factor, sync-in mode, skip and offset, date, time, 64
  // reserved bytes, number of devices, device ID, data length, output mode and settings, 8
  // reserved bytes.
  Bytes out;
  putBe32(out, kDeviceId);
  putBe16(out, std::uint16_t(std::lround(115200.0 / sample_rate_hz_)));
  putBe16(out, 0);
  putBe16(out, 0);
  putBe16(out, 0);
  putBe32(out, 0);
  for (const char* text : {"20191001", "12000000"})
    out.insert(out.end(), text, text + 8);
  out.insert(out.end(), 64, 0);
  putBe16(out, 1);
  putBe32(out, kDeviceId);
  putBe16(out, 0);  // data length of the legacy MTData: not used with MTData2
  putBe16(out, 0);
  putBe32(out, 0);
  out.insert(out.end(), 8, 0);
  return out;
}

Bytes EmulatedImu::handle(const Message& m) {
  const auto answer = [](std::uint8_t mid, const Bytes& data) { return encodeMessage(mid, data); };
  switch (m.mid) {
    case kGoToConfig:
      measuring_ = false;
      return answer(kGoToConfigAck, {});
    case kGoToMeasurement:
      if (measuring_)
        return answer(kError, {kInvalidMessage});  // valid in Config only
      measuring_ = true;
      return answer(kGoToMeasurementAck, {});
    case kWakeUpAck:
      measuring_ = false;
      return {};
    case kReqDeviceId: {
      Bytes id;
      putBe32(id, kDeviceId);
      return answer(kDeviceIdMessage, id);
    }
    case kReqProductCode: {
      const std::string code = kProductCode;
      return answer(kProductCodeMessage, Bytes(code.begin(), code.end()));
    }
    case kReqFirmwareRevision:
      return answer(kFirmwareRevision, Bytes(kFirmware, kFirmware + 3));
    case kReqConfiguration:
      if (measuring_)
        return answer(kError, {kInvalidMessage});
      return answer(kConfiguration, configurationReply());
    case kSetOutputConfiguration:
      if (measuring_)
        return answer(kError, {kInvalidMessage});
      // No data asks for the configuration; data sets it and the Ack echoes what was applied.
      return answer(kSetOutputConfigurationAck,
                    m.data.empty() ? outputConfigurationBytes() : applyOutputConfiguration(m.data));
    default:
      return answer(kError, {kInvalidMessage});
  }
}

Bytes EmulatedImu::sample(const ImuSample& s) {
  if (!measuring_ || outputs_.empty())
    return {};
  const std::uint64_t k = sample_index_++;
  // A message goes out when a data output is due (or with every sample when only the counter,
  // time and status are configured).
  bool has_data_output = false, data_due = false;
  for (const Output& o : outputs_) {
    if (isTimeOrStatus(o.id))
      continue;
    has_data_output = true;
    data_due = data_due || k % std::uint64_t(o.every_nth_sample) == 0;
  }
  if (has_data_output && !data_due)
    return {};
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const Eigen::Matrix3d rotation = rotationOf(s.attitude);
  Bytes data;
  for (const Output& o : outputs_) {
    if (!isTimeOrStatus(o.id) && k % std::uint64_t(o.every_nth_sample) != 0)
      continue;
    const Eigen::Vector3d& a = s.linear_acceleration_m_per_s2;
    const Eigen::Vector3d& w = s.angular_velocity_rad_per_s;
    switch (o.id & 0xFFF0) {
      case kPacketCounter:
        putBe16(data, kPacketCounter);
        data.push_back(2);
        putBe16(data, counter_);
        break;
      case kSampleTimeFine:
        putBe16(data, kSampleTimeFine);
        data.push_back(4);
        putBe32(data, std::uint32_t(std::llround(s.time_s * 1e4)));
        break;
      case kStatusWord:
        putBe16(data, kStatusWord);
        data.push_back(4);
        putBe32(data, 0x3);  // self test passed, filter valid
        break;
      case kQuaternion: {
        const Eigen::Quaterniond q(rotation);
        putPacket(data, o.id, {q.w(), q.x(), q.y(), q.z()});
        break;
      }
      case kEulerAngles:
        putPacket(data, o.id,
                  {s.attitude.roll_rad * kDeg, s.attitude.pitch_rad * kDeg,
                   s.attitude.yaw_rad * kDeg});
        break;
      case kAcceleration:
        putPacket(data, o.id, {a.x(), a.y(), a.z()});
        break;
      case kFreeAcceleration: {
        const Eigen::Vector3d free = rotation * a - Eigen::Vector3d(0, 0, 9.81);
        putPacket(data, o.id, {free.x(), free.y(), free.z()});
        break;
      }
      case kRateOfTurn:
        putPacket(data, o.id, {w.x(), w.y(), w.z()});
        break;
      default:
        break;
    }
  }
  ++counter_;
  return encodeMessage(kMtData2, data);
}

}  // namespace dyret::hw
