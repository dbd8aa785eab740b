// Random, truncated and mutated bytes into every parser: never a crash, never an endless loop,
// and valid packets still come through after garbage.
#include <gtest/gtest.h>

#include <random>

#include "engine/hw/dynamixel_protocol.h"
#include "engine/hw/mx_control_table.h"
#include "engine/hw/pose_stream.h"
#include "engine/hw/rosserial_protocol.h"
#include "engine/hw/xsens_protocol.h"

namespace dyret::hw {
namespace {

Bytes randomBytes(std::mt19937_64& rng, std::size_t n, bool header_heavy) {
  Bytes out(n);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> pick(0, 5);
  static const std::uint8_t headers[] = {0xFF, 0xFD, 0xFE, 0xFA, 0x00, 0x55};
  for (auto& b : out) {
    b = header_heavy && pick(rng) < 3 ? headers[pick(rng)] : std::uint8_t(byte(rng));
  }
  return out;
}

TEST(ProtocolFuzz, RandomBytesNeverBreakTheParsers) {
  std::mt19937_64 rng(20261214);
  for (int round = 0; round < 3000; ++round) {
    const Bytes junk = randomBytes(rng, 1 + rng() % 300, round % 2 == 0);
    dxl::PacketParser d;
    d.feed(junk);
    while (auto p = d.next()) {
      mx::ServoState s;
      mx::decodeStateBlock(p->parameters, s);
    }
    rosserial::FrameParser r;
    r.feed(junk);
    while (auto f = r.next()) {
      rosserial::decodeTopicInfo(f->data);
      rosserial::decodeCommand(f->data);
      rosserial::decodeBoardState(f->data);
    }
    xsens::MessageParser x;
    x.feed(junk);
    while (auto m = x.next()) {
      xsens::parseMtData2(m->data);
    }
    xsens::parseMtData2(junk);
    rosserial::decodeTopicInfo(junk);
    PoseLineParser pose;
    pose.feed(std::string(junk.begin(), junk.end()));
    while (pose.next()) {
    }
  }
}

TEST(ProtocolFuzz, MutatedValidPacketsAreRejectedOrParsedAndTheNextOneSurvives) {
  std::mt19937_64 rng(7);
  // Example 17's state-block reply from ID 3 (hardware-protocols.md §1.9).
  const Bytes good = fromHex(
      "FF FF FD 00 03 1B 00 55 00 64 00 F4 FF FB FF FF FF 34 08 00 00 00 00 00 00 34 08 00 00 79 "
      "00 26 9E 31");
  for (int round = 0; round < 2000; ++round) {
    Bytes bad = good;
    const int flips = 1 + int(rng() % 4);
    for (int i = 0; i < flips; ++i) {
      bad[rng() % bad.size()] ^= std::uint8_t(1 + rng() % 255);
    }
    bad.resize(rng() % 2 == 0 ? bad.size() : rng() % bad.size());  // sometimes truncated
    dxl::PacketParser parser;
    parser.feed(bad);
    parser.feed(good);
    bool saw_good = false;
    // A corrupt LEN may wait for bytes that never come: the host gives up on it at its timeout.
    for (int timeouts = 0; timeouts < 64 && !saw_good; ++timeouts) {
      while (auto p = parser.next()) {
        saw_good = saw_good || (p->id == 3 && p->parameters.size() == mx::kStateBlockLength);
      }
      parser.skipPartial();
    }
    EXPECT_TRUE(saw_good) << round;
  }
}

}  // namespace
}  // namespace dyret::hw
