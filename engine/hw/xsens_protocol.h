#pragma once

#include <cstdint>
#include <optional>

#include "engine/hw/byte_order.h"

namespace dyret::hw::xsens {

// Xsens MT binary protocol (Xbus, MTData2; hardware-protocols.md §4).

enum MessageId : std::uint8_t {
  kReqDeviceId = 0x00,
  kDeviceIdMessage = 0x01,
  kReqConfiguration = 0x0C,
  kConfiguration = 0x0D,
  kGoToMeasurement = 0x10,
  kGoToMeasurementAck = 0x11,
  kReqFirmwareRevision = 0x12,
  kFirmwareRevision = 0x13,
  kReqProductCode = 0x1C,
  kProductCodeMessage = 0x1D,
  kGoToConfig = 0x30,
  kGoToConfigAck = 0x31,
  kMtData2 = 0x36,
  kWakeUp = 0x3E,
  kWakeUpAck = 0x3F,
  kError = 0x42,
  kSetOutputConfiguration = 0xC0,
  kSetOutputConfigurationAck = 0xC1,
};

enum DataId : std::uint16_t {
  kPacketCounter = 0x1020,
  kSampleTimeFine = 0x1060,
  kQuaternion = 0x2010,
  kRotationMatrix = 0x2020,
  kEulerAngles = 0x2030,
  kAcceleration = 0x4020,
  kFreeAcceleration = 0x4030,
  kRateOfTurn = 0x8020,
  kStatusWord = 0xE020,
};

struct Message {
  std::uint8_t mid{0};
  Bytes data;
};

/// FA FF MID LEN [EXT LEN] DATA CS; the checksum makes every byte after FA sum to 0.
Bytes encodeMessage(std::uint8_t mid, const Bytes& data);

/// Splits a byte stream into messages; bad checksums are skipped and counted.
class MessageParser {
 public:
  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const Bytes& data) { feed(data.data(), data.size()); }
  std::optional<Message> next();
  std::size_t checksumErrors() const { return checksum_errors_; }

 private:
  Bytes buffer_;
  std::size_t checksum_errors_{0};
};

/// What DyRET needs of an MTData2 message; absent outputs stay unset.
struct ImuData {
  std::optional<std::uint16_t> packet_counter;
  std::optional<std::uint32_t> sample_time_fine;  ///< 0.1 ms ticks
  std::optional<double> euler_deg[3];             ///< roll, pitch, yaw
  std::optional<double> quaternion[4];            ///< w, x, y, z
  std::optional<double> acceleration[3];          ///< m/s^2, with gravity
  std::optional<double> rate_of_turn[3];          ///< rad/s
  std::optional<std::uint32_t> status_word;
};

/// Parses an MTData2 payload (float32, fixed 12.20, fixed 16.32 and float64 precisions; unknown
/// identifiers skipped by their size). nullopt when a packet runs past the end.
std::optional<ImuData> parseMtData2(const Bytes& data);

/// The output configuration the host asks for (counter, time, Euler, acceleration, rate of turn,
/// status word at `rate_hz`).
Bytes outputConfiguration(std::uint16_t rate_hz);

}  // namespace dyret::hw::xsens
