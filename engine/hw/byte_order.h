// engine/hw: the robot's devices (servo bus, leg-length actuator board, IMU, pose stream), their
// byte protocols, the links they come over, safety gates and the emulated robot. No Qt.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace dyret::hw {

using Bytes = std::vector<std::uint8_t>;

inline void putLe16(Bytes& out, std::uint16_t v) {
  out.push_back(std::uint8_t(v & 0xFF));
  out.push_back(std::uint8_t(v >> 8));
}
inline void putLe32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    out.push_back(std::uint8_t((v >> (8 * i)) & 0xFF));
  }
}
inline void putBe16(Bytes& out, std::uint16_t v) {
  out.push_back(std::uint8_t(v >> 8));
  out.push_back(std::uint8_t(v & 0xFF));
}
inline void putBe32(Bytes& out, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) {
    out.push_back(std::uint8_t((v >> (8 * i)) & 0xFF));
  }
}
inline void putLeFloat(Bytes& out, float f) {
  std::uint32_t v = 0;
  std::memcpy(&v, &f, 4);
  putLe32(out, v);
}
inline void putBeFloat(Bytes& out, float f) {
  std::uint32_t v = 0;
  std::memcpy(&v, &f, 4);
  putBe32(out, v);
}
inline std::uint16_t le16(const std::uint8_t* p) {
  return std::uint16_t(p[0] | (p[1] << 8));
}
inline std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}
inline std::uint16_t be16(const std::uint8_t* p) {
  return std::uint16_t((p[0] << 8) | p[1]);
}
inline std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}
inline float leFloat(const std::uint8_t* p) {
  const std::uint32_t v = le32(p);
  float f = 0;
  std::memcpy(&f, &v, 4);
  return f;
}
inline float beFloat(const std::uint8_t* p) {
  const std::uint32_t v = be32(p);
  float f = 0;
  std::memcpy(&f, &v, 4);
  return f;
}
inline double beDouble(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) {
    v = (v << 8) | p[i];
  }
  double d = 0;
  std::memcpy(&d, &v, 8);
  return d;
}

/// Parses hex text ("FF FF FD 00 ...") into bytes; for tests and fault scripts.
inline Bytes fromHex(const char* text) {
  Bytes out;
  int nibble = -1;
  for (const char* c = text; *c != '\0'; ++c) {
    int v = -1;
    if (*c >= '0' && *c <= '9')
      v = *c - '0';
    if (*c >= 'a' && *c <= 'f')
      v = *c - 'a' + 10;
    if (*c >= 'A' && *c <= 'F')
      v = *c - 'A' + 10;
    if (v < 0)
      continue;
    if (nibble < 0) {
      nibble = v;
    } else {
      out.push_back(std::uint8_t(nibble * 16 + v));
      nibble = -1;
    }
  }
  return out;
}

}  // namespace dyret::hw
