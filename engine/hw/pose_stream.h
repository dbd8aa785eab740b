#pragma once

#include <optional>
#include <string>

namespace dyret::hw {

/// One position of the robot from a motion-capture bridge.
struct PoseSample {
  double time_s{0.0};
  double x_m{0.0}, y_m{0.0}, z_m{0.0};
  double yaw_rad{0.0};
};

/// The line-based pose stream (TCP or UDP, ASCII, one pose per line):
///
///     pose <time_s> <x_m> <y_m> <z_m> <yaw_rad>\n
///
/// x is sideways, y forward, z up (the evaluation's frame). Lines starting with '#' are
/// comments; malformed lines and lines over 200 characters are counted and skipped.
class PoseLineParser {
 public:
  void feed(const std::string& text);
  std::optional<PoseSample> next();
  std::size_t badLines() const { return bad_lines_; }

 private:
  std::string buffer_;
  std::size_t bad_lines_{0};
};

/// The line for a pose (what the emulator's bridge sends).
std::string poseLine(const PoseSample& pose);

}  // namespace dyret::hw
