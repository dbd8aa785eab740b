#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/hw/byte_link.h"
#include "engine/hw/dynamixel_protocol.h"
#include "engine/hw/mx_control_table.h"

namespace dyret::hw {

/// The host side of DyRET's Dynamixel bus: 12 servos, IDs 0..11 in leg order (FL, FR, BR, BL;
/// coxa, femur, tibia), Status Return Level 1 (writes get no reply). Every read has a timeout and
/// a bounded number of retries; then it throws.
class ServoBus {
 public:
  struct Options {
    int reply_timeout_ms{30};
    int retries{2};  ///< tries after the first
  };
  ServoBus(ByteLink& link, Options options);
  explicit ServoBus(ByteLink& link) : ServoBus(link, Options{}) {}

  static constexpr int kServos = 12;

  /// Model number of a servo. @throws HardwareError when it does not answer
  std::uint16_t ping(std::uint8_t id);
  /// Torque on/off for all servos (one write each), and the reply level DyRET uses.
  void setTorque(bool on);
  void setStatusReturnLevel(std::uint8_t level);
  /// What the robot's node writes after torque-on and after a restart: each servo's position
  /// P, I and D gains (one write each, in that order), from model/dyret_servo_gains.h.
  void writePositionGains();
  /// Profile Velocity (112, 0.229 rpm; 0: none) of all 12 in one sync write.
  void setProfileVelocity(std::uint32_t value);
  /// Goal positions of all 12 servos in one sync write (raw units).
  void writeGoals(const std::array<std::int32_t, kServos>& raw);
  /// The 23-byte state block of all 12 servos in one sync read; also the ERR byte of each.
  /// @throws HardwareError after the retries when any reply is missing or corrupt
  void readStates(std::array<mx::ServoState, kServos>& states,
                  std::array<std::uint8_t, kServos>& errors);
  /// Hardware Error Status (70) of one servo.
  std::uint8_t readHardwareError(std::uint8_t id);
  /// Hardware Error Status of all 12 in one sync read.
  std::array<std::uint8_t, kServos> readHardwareErrors();
  void reboot(std::uint8_t id);


 private:
  /// Sends `packet` and collects status packets from `ids` in order, retrying the whole exchange.
  std::vector<dxl::Packet> exchange(const Bytes& packet, const std::vector<std::uint8_t>& ids,
                                    const char* what);

  ByteLink& link_;
  Options options_;
  dxl::PacketParser parser_;
};

}  // namespace dyret::hw
