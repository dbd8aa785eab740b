#include "engine/hw/xsens_protocol.h"

#include <cmath>

namespace dyret::hw::xsens {

Bytes encodeMessage(std::uint8_t mid, const Bytes& data) {
  Bytes out = {0xFA, 0xFF, mid};
  if (data.size() >= 255) {
    out.push_back(0xFF);
    putBe16(out, std::uint16_t(data.size()));
  } else {
    out.push_back(std::uint8_t(data.size()));
  }
  out.insert(out.end(), data.begin(), data.end());
  unsigned sum = 0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    sum += out[i];
  }
  out.push_back(std::uint8_t((256 - (sum % 256)) % 256));
  return out;
}

void MessageParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  constexpr std::size_t kMaxBuffer = 1 << 17;
  if (buffer_.size() > kMaxBuffer) {
    buffer_.erase(buffer_.begin(), buffer_.end() - long(kMaxBuffer));
  }
}

std::optional<Message> MessageParser::next() {
  for (;;) {
    std::size_t start = 0;
    while (start + 1 < buffer_.size() && !(buffer_[start] == 0xFA && buffer_[start + 1] == 0xFF)) {
      ++start;
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + long(start));
    if (buffer_.size() < 5) {
      return std::nullopt;
    }
    std::size_t header = 4;
    std::size_t length = buffer_[3];
    if (length == 0xFF) {
      if (buffer_.size() < 7) {
        return std::nullopt;
      }
      length = be16(&buffer_[4]);
      header = 6;
    }
    if (buffer_.size() < header + length + 1) {
      return std::nullopt;
    }
    unsigned sum = 0;
    for (std::size_t i = 1; i < header + length + 1; ++i) {
      sum += buffer_[i];
    }
    if (sum % 256 != 0) {
      ++checksum_errors_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    Message m;
    m.mid = buffer_[2];
    m.data.assign(buffer_.begin() + long(header), buffer_.begin() + long(header + length));
    buffer_.erase(buffer_.begin(), buffer_.begin() + long(header + length + 1));
    return m;
  }
}

namespace {

/// Reads `count` values of the precision in the identifier's low bits; false on a size mismatch.
bool readValues(std::uint16_t id, const std::uint8_t* p, std::size_t size, int count,
                std::optional<double>* out) {
  const int precision = id & 0x3;
  const std::size_t width = precision == 0 ? 4 : precision == 1 ? 4 : precision == 2 ? 6 : 8;
  if (size != width * std::size_t(count)) {
    return false;
  }
  for (int i = 0; i < count; ++i) {
    const std::uint8_t* v = p + width * std::size_t(i);
    switch (precision) {
      case 0:
        out[i] = beFloat(v);
        break;
      case 1:
        out[i] = double(std::int32_t(be32(v))) / double(1 << 20);
        break;
      case 2: {
        // 32-bit fraction, then a 16-bit signed integer part.
        const std::int64_t whole = std::int64_t(std::int16_t(be16(v + 4)));
        out[i] = double(whole) + double(be32(v)) / 4294967296.0;
        break;
      }
      default:
        out[i] = beDouble(v);
    }
  }
  return true;
}

}  // namespace

std::optional<ImuData> parseMtData2(const Bytes& d) {
  ImuData out;
  std::size_t offset = 0;
  while (offset < d.size()) {
    if (offset + 3 > d.size()) {
      return std::nullopt;
    }
    const std::uint16_t id = be16(&d[offset]);
    const std::size_t size = d[offset + 2];
    offset += 3;
    if (offset + size > d.size()) {
      return std::nullopt;
    }
    const std::uint8_t* p = &d[offset];
    const std::uint16_t kind = id & 0xFFF0;
    bool ok = true;
    if (id == kPacketCounter) {
      ok = size == 2;
      if (ok)
        out.packet_counter = be16(p);
    } else if (id == kSampleTimeFine) {
      ok = size == 4;
      if (ok)
        out.sample_time_fine = be32(p);
    } else if (id == kStatusWord) {
      ok = size == 4;
      if (ok)
        out.status_word = be32(p);
    } else if ((kind & 0xFFF0) == (kEulerAngles & 0xFFF0) && (id & 0x000C) == 0) {
      ok = readValues(id, p, size, 3, out.euler_deg);
    } else if ((kind & 0xFFF0) == (kQuaternion & 0xFFF0) && (id & 0x000C) == 0) {
      ok = readValues(id, p, size, 4, out.quaternion);
    } else if (kind == kAcceleration) {
      ok = readValues(id, p, size, 3, out.acceleration);
    } else if (kind == kRateOfTurn) {
      ok = readValues(id, p, size, 3, out.rate_of_turn);
    }
    // Any other identifier (or an orientation in NED/NWU) is skipped by its size.
    if (!ok) {
      return std::nullopt;
    }
    offset += size;
  }
  return out;
}

Bytes outputConfiguration(std::uint16_t rate_hz) {
  Bytes out;
  for (std::uint16_t id : {kPacketCounter, kSampleTimeFine}) {
    putBe16(out, id);
    putBe16(out, 0xFFFF);
  }
  for (std::uint16_t id : {kEulerAngles, kAcceleration, kRateOfTurn}) {
    putBe16(out, id);
    putBe16(out, rate_hz);
  }
  putBe16(out, kStatusWord);
  putBe16(out, 0xFFFF);
  return out;
}

}  // namespace dyret::hw::xsens
