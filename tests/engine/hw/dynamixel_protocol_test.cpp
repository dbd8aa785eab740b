// Dynamixel Protocol 2.0 against the worked packets of hardware-protocols.md §1.9.
#include "engine/hw/dynamixel_protocol.h"

#include <gtest/gtest.h>

#include <cstring>

#include "engine/hw/mx_control_table.h"

namespace dyret::hw {
namespace {

TEST(DynamixelCrc, CheckValueAndTableEntries) {
  const char* check = "123456789";
  EXPECT_EQ(dxl::crc16(reinterpret_cast<const std::uint8_t*>(check), 9), 0xFEE8);
  const Bytes ping_header = fromHex("FF FF FD 00 01 03 00 01");
  EXPECT_EQ(dxl::crc16(ping_header.data(), ping_header.size()), 0x4E19);
  const std::uint8_t one = 1;
  EXPECT_EQ(dxl::crc16(&one, 1), 0x8005);  // T[1] with a zero register
}

TEST(DynamixelPackets, InstructionsMatchTheManual) {
  EXPECT_EQ(dxl::ping(1), fromHex("FF FF FD 00 01 03 00 01 19 4E"));
  EXPECT_EQ(dxl::ping(dxl::kBroadcastId), fromHex("FF FF FD 00 FE 03 00 01 31 42"));
  EXPECT_EQ(dxl::read(1, 132, 4), fromHex("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15"));
  EXPECT_EQ(dxl::write(1, 116, {0x00, 0x02, 0x00, 0x00}),
            fromHex("FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89"));
  EXPECT_EQ(dxl::syncWrite(116, {1, 2}, {{0x96, 0, 0, 0}, {0xAA, 0, 0, 0}}),
            fromHex("FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87"));
  EXPECT_EQ(dxl::syncRead(132, 4, {1, 2}),
            fromHex("FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA"));
  EXPECT_EQ(dxl::write(1, mx::kTorqueEnable, {1}),
            fromHex("FF FF FD 00 01 06 00 03 40 00 01 DB 66"));
  EXPECT_EQ(dxl::reboot(0), fromHex("FF FF FD 00 00 03 00 08 2C DA"));
  EXPECT_EQ(
      dxl::syncRead(mx::kStateBlockAddress, mx::kStateBlockLength,
                    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}),
      fromHex("FF FF FD 00 FE 13 00 82 7C 00 17 00 00 01 02 03 04 05 06 07 08 09 0A 0B E5 F2"));
}

TEST(DynamixelPackets, StatusPacketsMatchTheManual) {
  EXPECT_EQ(dxl::encodeStatus(1, 0, {0x06, 0x04, 0x26}),
            fromHex("FF FF FD 00 01 07 00 55 00 06 04 26 65 5D"));
  EXPECT_EQ(dxl::encodeStatus(1, 0, {}), fromHex("FF FF FD 00 01 04 00 55 00 A1 0C"));
  EXPECT_EQ(dxl::encodeStatus(1, 0x80, {0x04}), fromHex("FF FF FD 00 01 05 00 55 80 04 41 21"));
}

TEST(DynamixelStuffing, BothDirectionsAndRoundTrip) {
  // Example 19: an instruction whose data holds the header.
  EXPECT_EQ(dxl::write(1, 116, {0xFF, 0xFF, 0xFD, 0x00}),
            fromHex("FF FF FD 00 01 0A 00 03 74 00 FF FF FD FD 00 21 E7"));
  // Example 18: a status packet (current -1, velocity -3).
  const Bytes stuffed = fromHex("FF FF FD 00 01 0B 00 55 00 FF FF FD FD FF FF FF 58 6C");
  EXPECT_EQ(dxl::encodeStatus(1, 0, {0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFF}), stuffed);
  dxl::PacketParser parser;
  parser.feed(stuffed);
  const auto packet = parser.next();
  ASSERT_TRUE(packet.has_value());
  EXPECT_EQ(packet->parameters, fromHex("FF FF FD FF FF FF"));
}

TEST(DynamixelParser, SyncReadRepliesInOrderAcrossSplitReads) {
  const Bytes replies = fromHex(
      "00 13 FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0 FF FF FD 00 02 08 00 55 00 1F 08 00 00 "
      "BA "
      "BE");
  dxl::PacketParser parser;
  for (std::uint8_t b : replies) {  // one byte at a time, as a slow link delivers them
    parser.feed(&b, 1);
  }
  const auto a = parser.next();
  const auto b = parser.next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, 1);
  EXPECT_EQ(le32(a->parameters.data()), 166U);
  EXPECT_EQ(b->id, 2);
  EXPECT_EQ(le32(b->parameters.data()), 2079U);
  EXPECT_FALSE(parser.next().has_value());
  EXPECT_EQ(parser.skippedBytes(), 2U);
}

TEST(DynamixelParser, ACorruptPacketIsCountedAndTheNextOneStillParses) {
  Bytes bytes = fromHex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C1");  // CRC off by one
  const Bytes good = fromHex("FF FF FD 00 02 08 00 55 00 1F 08 00 00 BA BE");
  bytes.insert(bytes.end(), good.begin(), good.end());
  dxl::PacketParser parser;
  parser.feed(bytes);
  const auto p = parser.next();
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->id, 2);
  EXPECT_EQ(parser.crcErrors(), 1U);
}

TEST(MxControlTable, StateBlockOfExample17) {
  const Bytes reply = fromHex(
      "FF FF FD 00 03 1B 00 55 00 64 00 F4 FF FB FF FF FF 34 08 00 00 00 00 00 00 34 08 00 00 79 "
      "00 26 9E 31");
  dxl::PacketParser parser;
  parser.feed(reply);
  const auto p = parser.next();
  ASSERT_TRUE(p.has_value());
  mx::ServoState s;
  ASSERT_TRUE(mx::decodeStateBlock(p->parameters, s));
  EXPECT_NEAR(s.pwm_fraction, 100.0 / 885.0, 1e-12);
  EXPECT_NEAR(s.current_a, -12 * 0.00336, 1e-12);
  EXPECT_NEAR(s.velocity_rad_per_s, -5 * mx::kVelocityUnitRadPerS, 1e-12);
  EXPECT_EQ(s.position_raw, 2100);
  EXPECT_NEAR(s.voltage_v, 12.1, 1e-9);
  EXPECT_EQ(s.temperature_c, 38.0);
}

TEST(MxControlTable, DyretAngleMapping) {
  EXPECT_EQ(mx::angleToRaw(0.0), 2048);
  EXPECT_NEAR(mx::rawToAngle(2048), 0.0, 1e-12);
  EXPECT_NEAR(mx::rawToAngle(3072), 3.14159265358979 / 2.0, 1e-12);
  for (double a = -1.6; a <= 1.6; a += 0.01) {
    EXPECT_NEAR(mx::rawToAngle(mx::angleToRaw(a)), a, 0.0025)
        << a;  // one count + the 4095/4096 skew
  }
}

}  // namespace
}  // namespace dyret::hw
