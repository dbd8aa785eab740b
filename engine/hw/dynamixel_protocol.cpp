#include "engine/hw/dynamixel_protocol.h"

#include <array>

namespace dyret::hw::dxl {

namespace {

constexpr std::array<std::uint16_t, 256> makeCrcTable() {
  std::array<std::uint16_t, 256> table{};
  for (int i = 0; i < 256; ++i) {
    std::uint16_t crc = std::uint16_t(i << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) ? std::uint16_t((crc << 1) ^ 0x8005) : std::uint16_t(crc << 1);
    }
    table[std::size_t(i)] = crc;
  }
  return table;
}
constexpr auto kCrcTable = makeCrcTable();

/// Inserts FD after every FF FF FD (the header must never appear inside a packet).
Bytes stuff(const Bytes& raw) {
  Bytes out;
  out.reserve(raw.size() + raw.size() / 3);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    out.push_back(raw[i]);
    if (i >= 2 && raw[i] == 0xFD && raw[i - 1] == 0xFF && raw[i - 2] == 0xFF) {
      out.push_back(0xFD);
    }
  }
  return out;
}

Bytes unstuff(const std::uint8_t* data, std::size_t size) {
  Bytes out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(data[i]);
    if (i >= 2 && i + 1 < size && data[i] == 0xFD && data[i - 1] == 0xFF && data[i - 2] == 0xFF &&
        data[i + 1] == 0xFD) {
      ++i;  // drop the inserted FD
    }
  }
  return out;
}

/// Header, ID, LEN, then `body` (INST [ERR] params, stuffed), then the CRC over all of it.
Bytes frame(std::uint8_t id, const Bytes& body_unstuffed, std::size_t unstuffed_prefix) {
  // Stuffing covers the parameters (and a status packet's ERR); INST never takes part in it.
  Bytes body(body_unstuffed.begin(), body_unstuffed.begin() + long(unstuffed_prefix));
  const Bytes rest =
      stuff(Bytes(body_unstuffed.begin() + long(unstuffed_prefix), body_unstuffed.end()));
  body.insert(body.end(), rest.begin(), rest.end());
  Bytes out = {0xFF, 0xFF, 0xFD, 0x00, id};
  putLe16(out, std::uint16_t(body.size() + 2));
  out.insert(out.end(), body.begin(), body.end());
  putLe16(out, crc16(out.data(), out.size()));
  return out;
}

}  // namespace

std::uint16_t crc16(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) {
    const std::uint8_t index = std::uint8_t((crc >> 8) ^ data[i]);
    crc = std::uint16_t((crc << 8) ^ kCrcTable[index]);
  }
  return crc;
}

Bytes encodeInstruction(std::uint8_t id, std::uint8_t instruction, const Bytes& parameters) {
  Bytes body = {instruction};
  body.insert(body.end(), parameters.begin(), parameters.end());
  return frame(id, body, 1);
}

Bytes encodeStatus(std::uint8_t id, std::uint8_t error, const Bytes& parameters) {
  Bytes body = {kStatus, error};
  body.insert(body.end(), parameters.begin(), parameters.end());
  return frame(id, body, 1);
}

Bytes ping(std::uint8_t id) {
  return encodeInstruction(id, kPing, {});
}

Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Bytes p;
  putLe16(p, address);
  putLe16(p, length);
  return encodeInstruction(id, kRead, p);
}

Bytes write(std::uint8_t id, std::uint16_t address, const Bytes& data) {
  Bytes p;
  putLe16(p, address);
  p.insert(p.end(), data.begin(), data.end());
  return encodeInstruction(id, kWrite, p);
}

Bytes reboot(std::uint8_t id) {
  return encodeInstruction(id, kReboot, {});
}

Bytes syncRead(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids) {
  Bytes p;
  putLe16(p, address);
  putLe16(p, length);
  p.insert(p.end(), ids.begin(), ids.end());
  return encodeInstruction(kBroadcastId, kSyncRead, p);
}

Bytes syncWrite(std::uint16_t address, const std::vector<std::uint8_t>& ids,
                const std::vector<Bytes>& data) {
  Bytes p;
  putLe16(p, address);
  putLe16(p, std::uint16_t(data.empty() ? 0 : data.front().size()));
  for (std::size_t i = 0; i < ids.size() && i < data.size(); ++i) {
    p.push_back(ids[i]);
    p.insert(p.end(), data[i].begin(), data[i].end());
  }
  return encodeInstruction(kBroadcastId, kSyncWrite, p);
}

void PacketParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  // A device streaming garbage must not grow the buffer without bound.
  constexpr std::size_t kMaxBuffer = 1 << 16;
  if (buffer_.size() > kMaxBuffer) {
    skipped_bytes_ += buffer_.size() - kMaxBuffer;
    buffer_.erase(buffer_.begin(), buffer_.end() - long(kMaxBuffer));
  }
}

std::optional<Packet> PacketParser::next() {
  for (;;) {
    // A header is FF FF FD followed by anything but FD (FF FF FD FD is stuffed data).
    std::size_t start = 0;
    while (start + 4 <= buffer_.size() &&
           !(buffer_[start] == 0xFF && buffer_[start + 1] == 0xFF && buffer_[start + 2] == 0xFD &&
             buffer_[start + 3] != 0xFD)) {
      ++start;
    }
    if (start > 0) {
      const std::size_t drop = std::min(start, buffer_.size() >= 3 ? buffer_.size() - 3 : 0);
      skipped_bytes_ += drop;
      buffer_.erase(buffer_.begin(), buffer_.begin() + long(drop));
      if (drop < start) {
        return std::nullopt;
      }
    }
    if (buffer_.size() < 7) {
      return std::nullopt;
    }
    const std::size_t length = le16(&buffer_[5]);
    constexpr std::size_t kMaxLength = 1024;  // far above any packet this program exchanges
    if (length < 3 || length > kMaxLength || buffer_[3] != 0x00) {
      ++skipped_bytes_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    if (buffer_.size() < 7 + length) {
      return std::nullopt;
    }
    const std::size_t total = 7 + length;
    const std::uint16_t expected = le16(&buffer_[total - 2]);
    if (crc16(buffer_.data(), total - 2) != expected) {
      ++crc_errors_;
      ++skipped_bytes_;
      buffer_.erase(buffer_.begin());  // resynchronise on the next header
      continue;
    }
    Packet packet;
    packet.id = buffer_[4];
    const Bytes body = unstuff(&buffer_[7], length - 2);
    buffer_.erase(buffer_.begin(), buffer_.begin() + long(total));
    packet.instruction = body[0];
    std::size_t offset = 1;
    if (packet.instruction == kStatus) {
      if (body.size() < 2) {
        ++skipped_bytes_;
        continue;
      }
      packet.error = body[1];
      offset = 2;
    }
    packet.parameters.assign(body.begin() + long(offset), body.end());
    return packet;
  }
}

void PacketParser::skipPartial() {
  if (!buffer_.empty()) {
    buffer_.erase(buffer_.begin());
    ++skipped_bytes_;
  }
}

std::string errorName(std::uint8_t error) {
  static const char* names[] = {"no error",         "result fail",      "instruction error",
                                "CRC error",        "data range error", "data length error",
                                "data limit error", "access error"};
  const std::uint8_t number = error & 0x7F;
  std::string text = number < 8 ? names[number] : "error " + std::to_string(number);
  if (error & kAlertBit) {
    text += " (hardware alert)";
  }
  return text;
}

}  // namespace dyret::hw::dxl
