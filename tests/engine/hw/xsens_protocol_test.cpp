// Xsens MT messages against the worked sequences of hardware-protocols.md §4.5.
#include "engine/hw/xsens_protocol.h"

#include <gtest/gtest.h>

namespace dyret::hw {
namespace {

using namespace xsens;

TEST(Xsens, CommandsOfTheProtocolNotes) {
  EXPECT_EQ(encodeMessage(kGoToConfig, {}), fromHex("FA FF 30 00 D1"));
  EXPECT_EQ(encodeMessage(kGoToConfigAck, {}), fromHex("FA FF 31 00 D0"));
  EXPECT_EQ(encodeMessage(kGoToMeasurement, {}), fromHex("FA FF 10 00 F1"));
  EXPECT_EQ(encodeMessage(kWakeUpAck, {}), fromHex("FA FF 3F 00 C2"));
  Bytes zeros(300, 0);
  const Bytes extended = encodeMessage(kMtData2, zeros);
  EXPECT_EQ(Bytes(extended.begin(), extended.begin() + 6), fromHex("FA FF 36 FF 01 2C"));
  EXPECT_EQ(extended.back(), 0x9F);
}

TEST(Xsens, MovellaMtData2Example) {
  MessageParser parser;
  parser.feed(fromHex(
      "FA FF 36 31 10 20 02 DF C5 10 60 04 00 45 9D A0 40 20 0C BE DC 9A FA 3F 54 9F 37 41 1C BB "
      "70 80 20 0C BB AA 5C 80 3B 8C 55 01 BB 81 33 00 E0 20 04 00 00 00 81 45"));
  const auto m = parser.next();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->mid, kMtData2);
  const auto d = parseMtData2(m->data);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(*d->packet_counter, 57285);
  EXPECT_EQ(*d->sample_time_fine, 4562336U);
  EXPECT_NEAR(*d->acceleration[0], -0.4309, 1e-4);
  EXPECT_NEAR(*d->acceleration[2], 9.7958, 1e-4);
  EXPECT_NEAR(*d->rate_of_turn[1], 0.00428, 1e-5);
  EXPECT_EQ(*d->status_word, 0x81U);
  EXPECT_FALSE(d->euler_deg[0].has_value());
}

TEST(Xsens, EulerInFloat32AndFloat64) {
  MessageParser parser;
  parser.feed(fromHex(
      "FA FF 36 23 10 20 02 04 D2 20 30 0C 3F C0 00 00 C0 10 00 00 42 B4 00 00 40 20 0C 3F 00 00 "
      "00 BE 80 00 00 41 1D 00 00 38"));
  parser.feed(fromHex(
      "FA FF 36 1B 20 33 18 3F F8 00 00 00 00 00 00 C0 02 00 00 00 00 00 00 40 56 80 00 00 00 00 "
      "00 36"));
  const auto a = parser.next();
  const auto b = parser.next();
  ASSERT_TRUE(a && b);
  const auto da = parseMtData2(a->data);
  const auto db = parseMtData2(b->data);
  ASSERT_TRUE(da && db);
  EXPECT_EQ(*da->packet_counter, 1234);
  EXPECT_DOUBLE_EQ(*da->euler_deg[1], -2.25);
  EXPECT_DOUBLE_EQ(*da->acceleration[2], 9.8125);
  EXPECT_DOUBLE_EQ(*db->euler_deg[0], 1.5);
  EXPECT_DOUBLE_EQ(*db->euler_deg[2], 90.0);
}

TEST(Xsens, TheHostsOutputConfiguration) {
  EXPECT_EQ(encodeMessage(kSetOutputConfiguration, outputConfiguration(100)).size(), 5U + 24U);
}

TEST(Xsens, TruncatedAndCorruptInputIsRefused) {
  EXPECT_FALSE(parseMtData2(fromHex("20 30 0C 3F C0")).has_value());
  EXPECT_FALSE(parseMtData2(fromHex("20 30 05 00 00 00 00 00")).has_value());  // wrong size
  EXPECT_TRUE(parseMtData2(fromHex("50 42 02 AA BB")).has_value());  // unknown id: skipped
  MessageParser parser;
  parser.feed(fromHex("FA FF 30 00 D2 FA FF 31 00 D0"));
  const auto m = parser.next();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->mid, kGoToConfigAck);
  EXPECT_EQ(parser.checksumErrors(), 1U);
}

}  // namespace
}  // namespace dyret::hw
