// rosserial against the worked frames of hardware-protocols.md §3.
#include "engine/hw/rosserial_protocol.h"

#include <gtest/gtest.h>

namespace dyret::hw {
namespace {

using namespace rosserial;

TEST(Rosserial, FramesOfTheProtocolNotes) {
  EXPECT_EQ(encodeFrame(kCommandTopic, encodeCommand({20.0F, 40.5F})),
            fromHex("FF FE 0C 00 F3 64 00 02 00 00 00 00 00 A0 41 00 00 22 42 54"));
  EXPECT_EQ(encodeFrame(kCommandTopic, encodeCommand({-100.0F})),
            fromHex("FF FE 08 00 F7 64 00 01 00 00 00 00 00 C8 C2 10"));
  EXPECT_EQ(encodeFrame(kPublisher, {}), fromHex("FF FE 00 00 FF 00 00 FF"));
  EXPECT_EQ(encodeFrame(kTxStop, {}), fromHex("FF FE 00 00 FF 0B 00 F4"));
  EXPECT_EQ(encodeFrame(kTime, encodeTime(0, 0)),
            fromHex("FF FE 08 00 F7 0A 00 00 00 00 00 00 00 00 00 F5"));
  EXPECT_EQ(encodeFrame(kTime, encodeTime(1560000000U, 500000000U)),
            fromHex("FF FE 08 00 F7 0A 00 00 B6 FB 5C 00 65 CD 1D 99"));
}

TEST(Rosserial, BoardStateOfExample3) {
  BoardState s;
  for (int i = 0; i < 8; ++i) {
    s.position_mm[i] = i % 2 == 0 ? 12.5F : 30.25F;
    s.raw[i] = i % 2 == 0 ? 512 : 600;
  }
  Bytes expected = fromHex("FF FE 40 00 BF 7D 00");
  for (int i = 0; i < 4; ++i) {
    const Bytes p = fromHex("00 00 48 41 00 00 F2 41");
    expected.insert(expected.end(), p.begin(), p.end());
  }
  expected.insert(expected.end(), 8, 0x00);
  for (int i = 0; i < 4; ++i) {
    const Bytes r = fromHex("00 02 58 02");
    expected.insert(expected.end(), r.begin(), r.end());
  }
  expected.insert(expected.end(), 8, 0x00);
  expected.push_back(0x22);
  const Bytes frame = encodeFrame(kStateTopic, encodeBoardState(s));
  EXPECT_EQ(frame, expected);
  FrameParser parser;
  parser.feed(frame);
  const auto f = parser.next();
  ASSERT_TRUE(f.has_value());
  const auto decoded = decodeBoardState(f->data);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_FLOAT_EQ(decoded->position_mm[3], 30.25F);
  EXPECT_EQ(decoded->raw[2], 512);
}

TEST(Rosserial, TopicInfoFramesOfExamples4And5) {
  const Bytes publisher = encodeFrame(
      kPublisher, encodeTopicInfo({kStateTopic, kStateTopicName, kStateType, kStateMd5, 512}));
  EXPECT_EQ(publisher.size(), 117U);
  EXPECT_EQ(Bytes(publisher.begin(), publisher.begin() + 9), fromHex("FF FE 6D 00 92 00 00 7D 00"));
  EXPECT_EQ(publisher.back(), 0x0C);
  const Bytes subscriber = encodeFrame(
      kSubscriber,
      encodeTopicInfo({kCommandTopic, kCommandTopicName, kCommandType, kCommandMd5, 512}));
  EXPECT_EQ(subscriber.size(), 121U);
  EXPECT_EQ(subscriber.back(), 0xDC);
  FrameParser parser;
  parser.feed(subscriber);
  const auto f = parser.next();
  ASSERT_TRUE(f.has_value());
  const auto info = decodeTopicInfo(f->data);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->md5sum, kCommandMd5);
  EXPECT_EQ(info->topic_id, kCommandTopic);
  EXPECT_EQ(info->buffer_size, 512);
}

TEST(Rosserial, BadFramesAreSkippedAndCounted) {
  Bytes bytes = fromHex("FF FE 0C 00 F3 64 00 02 00 00 00 00 00 A0 41 00 00 22 42 55");  // data sum
  const Bytes good = fromHex("FF FE 08 00 F7 64 00 01 00 00 00 00 00 C8 C2 10");
  bytes.insert(bytes.end(), good.begin(), good.end());
  FrameParser parser;
  parser.feed(bytes);
  const auto f = parser.next();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(decodeCommand(f->data), (std::vector<float>{-100.0F}));
  EXPECT_GE(parser.checksumErrors(), 1U);
  EXPECT_FALSE(decodeCommand(fromHex("05 00 00 00 00 00")).has_value());  // count beyond the data
  EXPECT_FALSE(decodeTopicInfo(fromHex("64 00 FF FF FF 7F")).has_value());
}

}  // namespace
}  // namespace dyret::hw
