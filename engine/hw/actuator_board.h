#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "engine/hw/byte_link.h"
#include "engine/hw/rosserial_protocol.h"

namespace dyret::hw {

/// The host side of DyRET's leg-length actuator board (an Arduino speaking rosserial): topic
/// negotiation with md5 checks, time sync, length commands and the board's state.
class ActuatorBoard {
 public:
  explicit ActuatorBoard(ByteLink& link) : link_(link) {}

  /// Asks for the board's topics and checks them against the messages this program speaks.
  /// @throws HardwareError when the board does not answer in `timeout_ms` or its md5s differ
  void connect(int timeout_ms = 3000);
  bool connected() const { return command_topic_ok_ && state_topic_ok_; }

  /// Lengths in mm: 8 values (FLf, FLt, FRf, FRt, BRf, BRt, BLf, BLt). The caller clamps them.
  void command(const std::vector<float>& lengths_mm);
  /// Homes every actuator (drives to the limit switches, then zeroes).
  void home();

  /// Reads what has arrived (answers time requests); true when a new state came.
  bool poll(int timeout_ms = 0);
  const std::optional<rosserial::BoardState>& state() const { return state_; }
  /// Seconds since the last state arrived (infinity before the first).
  double stateAgeS() const;
  /// True when the last state arrived after the last command (older states say nothing about it).
  bool stateIsAfterCommand() const { return state_ && state_time_ > command_time_; }
  std::size_t checksumErrors() const { return parser_.checksumErrors(); }
  /// Sends TX stop so the board drops its configuration (as rosserial does on shutdown).
  void disconnect();

 private:
  void handle(const rosserial::Frame& frame);

  ByteLink& link_;
  rosserial::FrameParser parser_;
  std::optional<rosserial::BoardState> state_;
  std::chrono::steady_clock::time_point state_time_{};
  std::chrono::steady_clock::time_point command_time_{};
  bool command_topic_ok_{false};
  bool state_topic_ok_{false};
  std::string topic_problem_;
};

}  // namespace dyret::hw
