#include "engine/hw/actuator_board.h"

#include <limits>

#include "engine/core/error.h"

namespace dyret::hw {

using namespace rosserial;

void ActuatorBoard::connect(int timeout_ms) {
  command_topic_ok_ = state_topic_ok_ = false;
  topic_problem_.clear();
  link_.discardInput();
  link_.write(encodeFrame(kPublisher, {}));  // the topic request
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!connected() && topic_problem_.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      throw HardwareError(link_.description() +
                          ": the actuator board did not announce its topics within " +
                          std::to_string(timeout_ms) + " ms");
    }
    poll(int(left));
  }
  if (!topic_problem_.empty()) {
    throw HardwareError(link_.description() + ": " + topic_problem_);
  }
}

void ActuatorBoard::command(const std::vector<float>& lengths_mm) {
  link_.write(encodeFrame(kCommandTopic, encodeCommand(lengths_mm)));
  command_time_ = std::chrono::steady_clock::now();
}

void ActuatorBoard::home() {
  command({-100.0F});
}

void ActuatorBoard::disconnect() {
  link_.write(encodeFrame(kTxStop, {}));
}

bool ActuatorBoard::poll(int timeout_ms) {
  Bytes incoming;
  link_.read(incoming, timeout_ms);
  parser_.feed(incoming);
  const bool had = state_.has_value();
  const auto before = state_time_;
  while (auto frame = parser_.next()) {
    handle(*frame);
  }
  return state_.has_value() && (!had || state_time_ != before);
}

double ActuatorBoard::stateAgeS() const {
  if (!state_) {
    return std::numeric_limits<double>::infinity();
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - state_time_).count();
}

void ActuatorBoard::handle(const Frame& frame) {
  if (frame.topic == kTime) {
    // The board's time request: answer with the host's clock.
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
    link_.write(encodeFrame(
        kTime, encodeTime(std::uint32_t(ns / 1000000000), std::uint32_t(ns % 1000000000))));
    return;
  }
  if (frame.topic == kPublisher || frame.topic == kSubscriber) {
    const auto info = decodeTopicInfo(frame.data);
    if (!info) {
      topic_problem_ = "malformed topic announcement";
      return;
    }
    const bool is_state = info->topic_name == kStateTopicName;
    const bool is_command = info->topic_name == kCommandTopicName;
    const char* md5 = is_state ? kStateMd5 : kCommandMd5;
    if ((is_state || is_command) && info->md5sum != md5) {
      topic_problem_ = "topic " + info->topic_name + ": message checksum " + info->md5sum +
                       " does not match " + md5 + " (different board firmware?)";
      return;
    }
    if (is_state && info->topic_id == kStateTopic)
      state_topic_ok_ = true;
    if (is_command && info->topic_id == kCommandTopic)
      command_topic_ok_ = true;
    return;
  }
  if (frame.topic == kStateTopic) {
    if (auto s = decodeBoardState(frame.data)) {
      state_ = *s;
      state_time_ = std::chrono::steady_clock::now();
    }
  }
  // Logs and unknown topics are ignored.
}

}  // namespace dyret::hw
