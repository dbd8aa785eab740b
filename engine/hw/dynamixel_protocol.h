#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/hw/byte_order.h"

namespace dyret::hw::dxl {

// Dynamixel Protocol 2.0 (hardware-protocols.md §1): framing, byte stuffing, CRC-16/BUYPASS.

inline constexpr std::uint8_t kBroadcastId = 0xFE;

enum Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kReboot = 0x08,
  kStatus = 0x55,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
  kBulkRead = 0x92,
  kBulkWrite = 0x93,
};

/// ERR byte of a status packet: bit 7 is the hardware alert, bits 0-6 the error number.
inline constexpr std::uint8_t kAlertBit = 0x80;

/// CRC-16 (polynomial 0x8005, initial 0, no reflection) over `data`.
std::uint16_t crc16(const std::uint8_t* data, std::size_t size, std::uint16_t crc = 0);

/// One decoded packet (instruction or status), parameters unstuffed.
struct Packet {
  std::uint8_t id{0};
  std::uint8_t instruction{0};
  std::uint8_t error{0};  ///< status packets only
  Bytes parameters;
};

/// An instruction packet on the wire: header, ID, LEN, INST, stuffed parameters, CRC.
Bytes encodeInstruction(std::uint8_t id, std::uint8_t instruction, const Bytes& parameters);
/// A status packet on the wire (what a servo sends).
Bytes encodeStatus(std::uint8_t id, std::uint8_t error, const Bytes& parameters);

Bytes ping(std::uint8_t id);
Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
Bytes write(std::uint8_t id, std::uint16_t address, const Bytes& data);
Bytes reboot(std::uint8_t id);
Bytes syncRead(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids);
/// `data[i]` goes to `ids[i]`; every entry has the same length.
Bytes syncWrite(std::uint16_t address, const std::vector<std::uint8_t>& ids,
                const std::vector<Bytes>& data);

/// Splits a byte stream into packets: finds headers, checks LEN and CRC, unstuffs. Bytes that do
/// not form a valid packet are skipped and counted, never thrown; any input is safe.
class PacketParser {
 public:
  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const Bytes& data) { feed(data.data(), data.size()); }
  /// The next complete packet, if any.
  std::optional<Packet> next();
  std::size_t crcErrors() const { return crc_errors_; }
  std::size_t skippedBytes() const { return skipped_bytes_; }
  void clear() { buffer_.clear(); }
  /// Gives up on the packet at the front (its LEN may be corrupt and wait for bytes that never
  /// come): the host calls this when a reply times out, and the search goes on from the next byte.
  void skipPartial();

 private:
  Bytes buffer_;
  std::size_t crc_errors_{0};
  std::size_t skipped_bytes_{0};
};

/// "result fail", "CRC error", ... for the error number of a status packet.
std::string errorName(std::uint8_t error);

}  // namespace dyret::hw::dxl
