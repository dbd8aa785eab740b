#pragma once

#include <cstdint>
#include <vector>

#include "engine/hw/dynamixel_protocol.h"
#include "engine/hw/emulated_servo.h"

namespace dyret::hw {

/// A Dynamixel Protocol 2.0 bus of emulated servos: which servo answers an instruction, what it
/// answers and when it stays silent (Status Return Level, broadcast), for Ping, Read, Write,
/// Reboot, Sync Read/Write and Bulk Read/Write, any IDs in any order, any address.
class EmulatedServoBus {
 public:
  /// Servo i gets ID i and the control table `tables[i]`.
  explicit EmulatedServoBus(const std::vector<const mx::ModelTable*>& tables);

  /// What one instruction did.
  struct Outcome {
    Bytes replies;                    ///< status packets, in the order the servos send them
    bool goal_position_written{false};  ///< some servo's Goal Position was written
    bool settings_changed{false};     ///< a write, reboot or shutdown may have changed a servo
    /// It switched the last servo's torque on (the host goes in ID order) and every servo's is
    /// on: the operator has stood the robot up.
    bool torque_on_for_all{false};
  };
  Outcome handle(const dxl::Packet& packet);

  std::size_t size() const { return servos_.size(); }
  /// By position on the bus (DyRET's servo index), not by ID.
  EmulatedServo& servo(std::size_t index) { return servos_[index]; }
  const EmulatedServo& servo(std::size_t index) const { return servos_[index]; }
  bool allTorqueOn() const;

 private:
  EmulatedServo* byId(std::uint8_t id);
  void reply(Outcome& out, const EmulatedServo& servo, std::uint8_t error, const Bytes& data);
  void write(Outcome& out, EmulatedServo& servo, std::uint16_t address, const Bytes& data,
             bool answer);
  bool torque_switched_on_{false};

  std::vector<EmulatedServo> servos_;
};

}  // namespace dyret::hw
