#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/hw/byte_order.h"

namespace dyret::hw::rosserial {

// rosserial protocol version 2 ("Hydro+", hardware-protocols.md §3): the host side that talks to
// DyRET's Arduino actuator board without ROS.

enum TopicId : std::uint16_t {
  kPublisher =
      0,  ///< device -> host: TopicInfo of a device publisher; host -> device: topic request
  kSubscriber = 1,  ///< device -> host: TopicInfo of a device subscriber
  kLog = 7,
  kTime = 10,
  kTxStop = 11,
};

/// The board's topics, numbered by the device (subscribe first, then advertise).
inline constexpr std::uint16_t kCommandTopic = 100;
inline constexpr std::uint16_t kStateTopic = 125;
inline constexpr const char* kCommandTopicName = "dyret/actuator_board/command";
inline constexpr const char* kStateTopicName = "dyret/actuator_board/state";
inline constexpr const char* kCommandType = "dyret_hardware/ActuatorBoardCommand";
inline constexpr const char* kStateType = "dyret_hardware/ActuatorBoardState";
inline constexpr const char* kCommandMd5 = "3d38d684f1da83a97953821045e0f85c";
inline constexpr const char* kStateMd5 = "1437af6ec742aac6aca7e263f6dae06d";

struct Frame {
  std::uint16_t topic{0};
  Bytes data;
};

/// FF FE, LEN (LE), length checksum, topic (LE), data, data checksum.
Bytes encodeFrame(std::uint16_t topic, const Bytes& data);

/// Splits a byte stream into frames; frames with a bad checksum are skipped and counted.
class FrameParser {
 public:
  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const Bytes& data) { feed(data.data(), data.size()); }
  std::optional<Frame> next();
  std::size_t checksumErrors() const { return checksum_errors_; }

 private:
  Bytes buffer_;
  std::size_t checksum_errors_{0};
};

struct TopicInfo {
  std::uint16_t topic_id{0};
  std::string topic_name;
  std::string message_type;
  std::string md5sum;
  std::int32_t buffer_size{0};
};
Bytes encodeTopicInfo(const TopicInfo& info);
/// nullopt when the payload is truncated or inconsistent.
std::optional<TopicInfo> decodeTopicInfo(const Bytes& data);

/// ActuatorBoardCommand {float32[] length}: 1 value (all; negative homes), 2 (femur, tibia) or 8
/// (FLf, FLt, FRf, FRt, BRf, BRt, BLf, BLt), in mm.
Bytes encodeCommand(const std::vector<float>& lengths_mm);
std::optional<std::vector<float>> decodeCommand(const Bytes& data);

/// ActuatorBoardState {float32[8] position; uint8[8] pwm; uint16[8] raw; uint8[8] status}.
struct BoardState {
  float position_mm[8]{};
  std::uint8_t pwm[8]{};
  std::uint16_t raw[8]{};
  std::uint8_t status[8]{};  ///< 0 resting, 1 running, 2 error (stuck)
};
inline constexpr std::uint8_t kResting = 0;
inline constexpr std::uint8_t kRunning = 1;
inline constexpr std::uint8_t kStuck = 2;
Bytes encodeBoardState(const BoardState& state);
std::optional<BoardState> decodeBoardState(const Bytes& data);

/// std_msgs/Time: uint32 sec, uint32 nsec.
Bytes encodeTime(std::uint32_t sec, std::uint32_t nsec);

}  // namespace dyret::hw::rosserial
