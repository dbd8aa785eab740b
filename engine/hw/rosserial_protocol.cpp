#include "engine/hw/rosserial_protocol.h"

namespace dyret::hw::rosserial {

namespace {

void putString(Bytes& out, const std::string& s) {
  putLe32(out, std::uint32_t(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

/// Reads a length-prefixed string at `offset`; false when it runs past the end.
bool getString(const Bytes& d, std::size_t& offset, std::string& out) {
  if (offset + 4 > d.size()) {
    return false;
  }
  const std::uint32_t n = le32(&d[offset]);
  offset += 4;
  if (n > d.size() - offset) {
    return false;
  }
  out.assign(d.begin() + long(offset), d.begin() + long(offset + n));
  offset += n;
  return true;
}

}  // namespace

Bytes encodeFrame(std::uint16_t topic, const Bytes& data) {
  Bytes out = {0xFF, 0xFE};
  putLe16(out, std::uint16_t(data.size()));
  out.push_back(std::uint8_t(255 - ((out[2] + out[3]) % 256)));
  putLe16(out, topic);
  out.insert(out.end(), data.begin(), data.end());
  unsigned sum = (topic & 0xFF) + (topic >> 8);
  for (std::uint8_t b : data) {
    sum += b;
  }
  out.push_back(std::uint8_t(255 - (sum % 256)));
  return out;
}

void FrameParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  constexpr std::size_t kMaxBuffer = 1 << 16;
  if (buffer_.size() > kMaxBuffer) {
    buffer_.erase(buffer_.begin(), buffer_.end() - long(kMaxBuffer));
  }
}

std::optional<Frame> FrameParser::next() {
  for (;;) {
    std::size_t start = 0;
    while (start + 1 < buffer_.size() && !(buffer_[start] == 0xFF && buffer_[start + 1] == 0xFE)) {
      ++start;
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + long(start));
    if (buffer_.size() < 8) {
      return std::nullopt;
    }
    if ((buffer_[2] + buffer_[3] + buffer_[4]) % 256 != 255) {
      ++checksum_errors_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    const std::size_t n = le16(&buffer_[2]);
    if (n > 4096) {  // larger than any buffer the board has (512 B)
      ++checksum_errors_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    if (buffer_.size() < n + 8) {
      return std::nullopt;
    }
    unsigned sum = buffer_[5] + buffer_[6];
    for (std::size_t i = 0; i < n; ++i) {
      sum += buffer_[7 + i];
    }
    if ((sum + buffer_[7 + n]) % 256 != 255) {
      ++checksum_errors_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    Frame frame;
    frame.topic = le16(&buffer_[5]);
    frame.data.assign(buffer_.begin() + 7, buffer_.begin() + long(7 + n));
    buffer_.erase(buffer_.begin(), buffer_.begin() + long(n + 8));
    return frame;
  }
}

Bytes encodeTopicInfo(const TopicInfo& info) {
  Bytes out;
  putLe16(out, info.topic_id);
  putString(out, info.topic_name);
  putString(out, info.message_type);
  putString(out, info.md5sum);
  putLe32(out, std::uint32_t(info.buffer_size));
  return out;
}

std::optional<TopicInfo> decodeTopicInfo(const Bytes& d) {
  TopicInfo info;
  if (d.size() < 2) {
    return std::nullopt;
  }
  info.topic_id = le16(&d[0]);
  std::size_t offset = 2;
  if (!getString(d, offset, info.topic_name) || !getString(d, offset, info.message_type) ||
      !getString(d, offset, info.md5sum) || offset + 4 != d.size()) {
    return std::nullopt;
  }
  info.buffer_size = std::int32_t(le32(&d[offset]));
  return info;
}

Bytes encodeCommand(const std::vector<float>& lengths_mm) {
  Bytes out;
  putLe32(out, std::uint32_t(lengths_mm.size()));
  for (float v : lengths_mm) {
    putLeFloat(out, v);
  }
  return out;
}

std::optional<std::vector<float>> decodeCommand(const Bytes& d) {
  if (d.size() < 4) {
    return std::nullopt;
  }
  const std::uint32_t n = le32(&d[0]);
  if (n > 64 || d.size() != 4 + 4 * std::size_t(n)) {
    return std::nullopt;
  }
  std::vector<float> values(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    values[i] = leFloat(&d[4 + 4 * i]);
  }
  return values;
}

Bytes encodeBoardState(const BoardState& s) {
  Bytes out;
  for (float p : s.position_mm)
    putLeFloat(out, p);
  for (std::uint8_t p : s.pwm)
    out.push_back(p);
  for (std::uint16_t r : s.raw)
    putLe16(out, r);
  for (std::uint8_t st : s.status)
    out.push_back(st);
  return out;
}

std::optional<BoardState> decodeBoardState(const Bytes& d) {
  if (d.size() != 64) {
    return std::nullopt;
  }
  BoardState s;
  for (int i = 0; i < 8; ++i) {
    s.position_mm[i] = leFloat(&d[std::size_t(4 * i)]);
    s.pwm[i] = d[std::size_t(32 + i)];
    s.raw[i] = le16(&d[std::size_t(40 + 2 * i)]);
    s.status[i] = d[std::size_t(56 + i)];
  }
  return s;
}

Bytes encodeTime(std::uint32_t sec, std::uint32_t nsec) {
  Bytes out;
  putLe32(out, sec);
  putLe32(out, nsec);
  return out;
}

}  // namespace dyret::hw::rosserial
