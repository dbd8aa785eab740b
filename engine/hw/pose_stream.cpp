#include "engine/hw/pose_stream.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace dyret::hw {

void PoseLineParser::feed(const std::string& text) {
  buffer_ += text;
  constexpr std::size_t kMaxBuffer = 1 << 16;
  if (buffer_.size() > kMaxBuffer) {
    buffer_.erase(0, buffer_.size() - kMaxBuffer);
    ++bad_lines_;
  }
}

std::optional<PoseSample> PoseLineParser::next() {
  for (;;) {
    const auto end = buffer_.find('\n');
    if (end == std::string::npos) {
      if (buffer_.size() > 200) {  // a line that never ends
        buffer_.clear();
        ++bad_lines_;
      }
      return std::nullopt;
    }
    std::string line = buffer_.substr(0, end);
    buffer_.erase(0, end + 1);
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream in(line);
    std::string word;
    PoseSample p;
    std::string rest;
    if (line.size() <= 200 && (in >> word) && word == "pose" &&
        (in >> p.time_s >> p.x_m >> p.y_m >> p.z_m >> p.yaw_rad) && !(in >> rest) &&
        std::isfinite(p.time_s) && std::isfinite(p.x_m) && std::isfinite(p.y_m) &&
        std::isfinite(p.z_m) && std::isfinite(p.yaw_rad)) {
      return p;
    }
    ++bad_lines_;
  }
}

std::string poseLine(const PoseSample& p) {
  char line[160];
  std::snprintf(line, sizeof line, "pose %.4f %.5f %.5f %.5f %.5f\n", p.time_s, p.x_m, p.y_m, p.z_m,
                p.yaw_rad);
  return line;
}

}  // namespace dyret::hw
