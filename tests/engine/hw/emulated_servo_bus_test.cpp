// The emulated servos against the e-Manual (MX-106(2.0), MX-64(2.0), Protocol 2.0): the control
// table read back item by item, writes stored, access and range errors, sync and bulk writes to
// any IDs in any order, reboot and per-servo shutdown. The instructions and the expected replies
// are the manual's worked packets (hardware-protocols.md §1.9) where it has one, bytes typed from
// the document, not built with the emulator's code.
#include "engine/hw/emulated_servo_bus.h"

#include <gtest/gtest.h>

#include "engine/model/servo_spec.h"

namespace dyret::hw {
namespace {

/// DyRET's bus: coxa MX-64, femur and tibia MX-106, IDs 0-11 in leg order.
EmulatedServoBus dyretBus() {
  std::vector<const mx::ModelTable*> tables;
  for (int i = 0; i < 12; ++i)
    tables.push_back(i % 3 == 0 ? &mx::mx64Table() : &mx::mx106Table());
  return EmulatedServoBus(tables);
}

dxl::Packet packetOf(const char* hex) {
  dxl::PacketParser parser;
  parser.feed(fromHex(hex));
  auto p = parser.next();
  EXPECT_TRUE(p.has_value()) << hex;
  return p.value_or(dxl::Packet{});
}

std::vector<dxl::Packet> repliesOf(const Bytes& bytes) {
  dxl::PacketParser parser;
  parser.feed(bytes);
  std::vector<dxl::Packet> out;
  while (auto p = parser.next())
    out.push_back(*p);
  return out;
}

/// Reads an item over the bus with a Read instruction; the reply's error goes to `error`.
std::int64_t readItem(EmulatedServoBus& bus, std::uint8_t id, std::uint16_t address,
                      std::uint16_t size, std::uint8_t* error = nullptr) {
  dxl::PacketParser parser;
  parser.feed(dxl::read(id, address, size));
  const auto replies = repliesOf(bus.handle(*parser.next()).replies);
  EXPECT_EQ(replies.size(), 1U);
  if (replies.empty())
    return -1;
  if (error)
    *error = replies[0].error;
  std::uint64_t v = 0;
  for (int i = int(replies[0].parameters.size()) - 1; i >= 0; --i)
    v = (v << 8) | replies[0].parameters[std::size_t(i)];
  return std::int64_t(v);
}

std::uint8_t writeItem(EmulatedServoBus& bus, std::uint8_t id, std::uint16_t address,
                       std::uint32_t value, std::uint8_t size) {
  Bytes data;
  for (std::uint8_t i = 0; i < size; ++i)
    data.push_back(std::uint8_t(value >> (8 * i)));
  dxl::PacketParser parser;
  parser.feed(dxl::write(id, address, data));
  const auto replies = repliesOf(bus.handle(*parser.next()).replies);
  return replies.empty() ? 0xFF : replies[0].error;
}

struct Expected {
  std::uint16_t address;
  std::uint16_t size;
  std::int64_t mx64;
  std::int64_t mx106;
};

TEST(EmulatedServoBus, TheControlTableReadsBackAsTheManualGivesIt) {
  EmulatedServoBus bus = dyretBus();
  // Initial values from the e-Manual's tables; ID and baud rate as DyRET set them (its index,
  // code 3 = 1 Mbps); the firmware version the emulator reports (44).
  const Expected items[] = {
      {0, 2, 311, 321},     {6, 1, 44, 44},        {8, 1, 3, 3},         {9, 1, 250, 250},
      {10, 1, 0, 0},        {11, 1, 3, 3},         {12, 1, 255, 255},    {13, 1, 2, 2},
      {20, 4, 0, 0},        {24, 4, 10, 10},       {31, 1, 80, 80},      {32, 2, 160, 160},
      {34, 2, 95, 95},      {36, 2, 885, 885},     {38, 2, 1941, 2047},  {40, 4, 32767, 32767},
      {44, 4, 435, 360},    {48, 4, 4095, 4095},   {52, 4, 0, 0},        {63, 1, 52, 52},
      {64, 1, 0, 0},        {65, 1, 0, 0},         {68, 1, 2, 2},        {69, 1, 0, 0},
      {70, 1, 0, 0},        {76, 2, 1920, 1920},   {78, 2, 100, 100},    {80, 2, 0, 0},
      {82, 2, 0, 0},        {84, 2, 850, 850},     {88, 2, 0, 0},        {90, 2, 0, 0},
      {98, 1, 0, 0},        {108, 4, 0, 0},        {112, 4, 0, 0},       {168, 2, 224, 224},
      {170, 2, 225, 225},   {222, 2, 251, 251},    {578, 2, 634, 634},   {632, 2, 661, 661},
  };
  for (std::uint8_t id : {0, 4}) {
    EXPECT_EQ(readItem(bus, id, 7, 1), id);
    for (const Expected& e : items) {
      std::uint8_t error = 0xFF;
      EXPECT_EQ(readItem(bus, id, e.address, e.size, &error), id == 0 ? e.mx64 : e.mx106)
          << "servo " << int(id) << " address " << e.address;
      EXPECT_EQ(error, 0) << e.address;
    }
  }
  // Past the table's end (661) is an access error, 7.
  std::uint8_t error = 0;
  readItem(bus, 1, 661, 2, &error);
  EXPECT_EQ(error, 7);
}

TEST(EmulatedServoBus, PingAndReadAnswerWithTheManualsBytes) {
  EmulatedServoBus bus = dyretBus();
  // Example 15: ping ID 0, an MX-64(2.0) with firmware 44; ping ID 4, an MX-106(2.0).
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 00 03 00 01 1A DA")).replies,
            fromHex("FF FF FD 00 00 07 00 55 00 37 01 2C 88 D0"));
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 04 03 00 01 19 0A")).replies,
            fromHex("FF FF FD 00 04 07 00 55 00 41 01 2C 2B 16"));
  // Example 14: read Hardware Error Status of ID 1: no error, one data byte 00.
  const auto replies = repliesOf(bus.handle(packetOf("FF FF FD 00 01 07 00 02 46 00 01 00 3C A3")).replies);
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].parameters, Bytes{0});
  // Nobody has ID 20: silence.
  EXPECT_TRUE(bus.handle(packetOf("FF FF FD 00 14 03 00 01 1F 4A")).replies.empty());
}

TEST(EmulatedServoBus, WritesAreStoredAndAnsweredAtReplyLevelTwo) {
  EmulatedServoBus bus = dyretBus();
  // Example 12: Profile Velocity = 10 to ID 1; example 13: Position P Gain = 1024 to ID 1. The
  // empty OK reply of ID 1 is example 4's.
  const Bytes ok = fromHex("FF FF FD 00 01 04 00 55 00 A1 0C");
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 01 09 00 03 70 00 0A 00 00 00 E7 61")).replies, ok);
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 01 07 00 03 54 00 00 04 5A CD")).replies, ok);
  EXPECT_EQ(readItem(bus, 1, 112, 4), 10);
  EXPECT_EQ(readItem(bus, 1, 84, 2), 1024);
  EXPECT_EQ(bus.servo(1).profileVelocity(), 10U);
  EXPECT_EQ(bus.servo(1).positionPGain(), 1024);
  // Every writable item keeps what was written: LED, the D and I gains, a RAM and an EEPROM item.
  EXPECT_EQ(writeItem(bus, 2, 65, 1, 1), 0);
  EXPECT_EQ(writeItem(bus, 2, 80, 160, 2), 0);
  EXPECT_EQ(writeItem(bus, 2, 82, 30, 2), 0);
  EXPECT_EQ(writeItem(bus, 2, 31, 70, 1), 0);  // torque off: the EEPROM is open
  EXPECT_EQ(readItem(bus, 2, 65, 1), 1);
  EXPECT_EQ(readItem(bus, 2, 80, 2), 160);
  EXPECT_EQ(readItem(bus, 2, 82, 2), 30);
  EXPECT_EQ(readItem(bus, 2, 31, 1), 70);
  // Example 11 sets Status Return Level 1 on ID 1: from then on its writes get no reply.
  bus.handle(packetOf("FF FF FD 00 01 06 00 03 44 00 01 88 E6"));
  EXPECT_TRUE(bus.handle(packetOf("FF FF FD 00 01 09 00 03 70 00 0A 00 00 00 E7 61")).replies.empty());
  EXPECT_EQ(readItem(bus, 1, 68, 1), 1);  // reads are still answered
}

TEST(EmulatedServoBus, ReadOnlyEepromWithTorqueAndOutOfRangeWritesAreRefused) {
  EmulatedServoBus bus = dyretBus();
  EXPECT_EQ(writeItem(bus, 3, 132, 100, 4), 7);  // Present Position is read-only
  EXPECT_EQ(writeItem(bus, 3, 14, 0, 1), 7);     // a gap in the table
  // Example 10: torque on for ID 1; then the EEPROM (Temperature Limit, 31) is locked.
  bus.handle(packetOf("FF FF FD 00 01 06 00 03 40 00 01 DB 66"));
  EXPECT_TRUE(bus.servo(1).torqueOn());
  EXPECT_EQ(writeItem(bus, 1, 31, 70, 1), 7);
  EXPECT_EQ(readItem(bus, 1, 31, 1), 80);
  EXPECT_EQ(writeItem(bus, 1, 64, 0, 1), 0);
  EXPECT_EQ(writeItem(bus, 1, 31, 70, 1), 0);
  // Half an item is a data length error (5); a value outside the item's range a range error
  // (4); a goal beyond the position limits in position mode a limit error (6).
  EXPECT_EQ(writeItem(bus, 1, 84, 5, 1), 5);
  EXPECT_EQ(writeItem(bus, 1, 65, 2, 1), 4);
  EXPECT_EQ(writeItem(bus, 1, 11, 2, 1), 4);  // operating mode 2 does not exist
  EXPECT_EQ(writeItem(bus, 1, 48, 3000, 4), 0);
  EXPECT_EQ(writeItem(bus, 1, 116, 3500, 4), 6);
  EXPECT_EQ(writeItem(bus, 1, 116, 2500, 4), 0);
  EXPECT_EQ(readItem(bus, 1, 116, 4), 2500);
}

TEST(EmulatedServoBus, SyncAndBulkWritesReachAnyIdsInAnyOrderAtAnyAddress) {
  EmulatedServoBus bus = dyretBus();
  // Example 16: Goal Position, ID 0 = 2048 and ID 1 = 3072, to two servos of twelve.
  const auto out =
      bus.handle(packetOf("FF FF FD 00 FE 11 00 83 74 00 04 00 00 00 08 00 00 01 00 0C 00 00 A4 2C"));
  EXPECT_TRUE(out.replies.empty());
  EXPECT_TRUE(out.goal_position_written);
  EXPECT_EQ(bus.servo(0).goalPosition(), 2048);
  EXPECT_EQ(bus.servo(1).goalPosition(), 3072);
  // Descending IDs, another address (Profile Velocity): built by hand.
  std::vector<std::uint8_t> ids;
  std::vector<Bytes> data;
  for (int id = 11; id >= 0; --id) {
    ids.push_back(std::uint8_t(id));
    data.push_back({std::uint8_t(20 + id), 0, 0, 0});
  }
  dxl::PacketParser parser;
  parser.feed(dxl::syncWrite(112, ids, data));
  const auto speeds = bus.handle(*parser.next());
  EXPECT_FALSE(speeds.goal_position_written);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_EQ(bus.servo(i).profileVelocity(), 20U + i);
  // Example 9, Bulk Write: ID 1 Max Voltage Limit (32) = 160, ID 2 Temperature Limit (31) = 80.
  bus.handle(packetOf("FF FF FD 00 FE 10 00 93 01 20 00 02 00 A0 00 02 1F 00 01 00 50 B7 68"));
  EXPECT_EQ(readItem(bus, 1, 32, 2), 160);
  EXPECT_EQ(readItem(bus, 2, 31, 1), 80);
}

TEST(EmulatedServoBus, SyncAndBulkReadsAnswerInTheListedOrder) {
  EmulatedServoBus bus = dyretBus();
  // Example 6 asks IDs 1 and 2 for Present Position; example 8 bulk-reads ID 1's voltage and
  // ID 2's temperature.
  auto replies =
      repliesOf(bus.handle(packetOf("FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA")).replies);
  ASSERT_EQ(replies.size(), 2U);
  EXPECT_EQ(replies[0].id, 1);
  EXPECT_EQ(replies[1].id, 2);
  EXPECT_EQ(replies[0].parameters.size(), 4U);
  replies = repliesOf(
      bus.handle(packetOf("FF FF FD 00 FE 0D 00 92 01 90 00 02 00 02 92 00 01 00 1A 05")).replies);
  ASSERT_EQ(replies.size(), 2U);
  EXPECT_EQ(replies[0].parameters.size(), 2U);
  EXPECT_EQ(replies[1].parameters.size(), 1U);
}

TEST(EmulatedServoBus, AnIndirectDataByteReadsTheAddressItPointsTo) {
  EmulatedServoBus bus = dyretBus();
  EXPECT_EQ(writeItem(bus, 5, 168, 84, 2), 0);  // Indirect Address 1 -> P gain, low byte
  EXPECT_EQ(writeItem(bus, 5, 170, 85, 2), 0);  //                 2 -> its high byte
  EXPECT_EQ(readItem(bus, 5, 224, 2), 850);
  EXPECT_EQ(writeItem(bus, 5, 224, 0x0400, 2), 0);
  EXPECT_EQ(readItem(bus, 5, 84, 2), 1024);
}

// Packets below that the manual has no example of were built by the manual's rules (CRC-16
// 0x8005 over header to parameters) with a separate script, checked on the manual's examples.
TEST(EmulatedServoBus, ARebootAnswersRestoresTheRamAndLeavesTheOthersAlone) {
  EmulatedServoBus bus = dyretBus();
  writeItem(bus, 0, 31, 70, 1);  // EEPROM, written with the torque off: kept over the reboot
  for (std::uint8_t id = 0; id < 12; ++id) {
    writeItem(bus, id, 64, 1, 1);
    writeItem(bus, id, 84, 1024, 2);
    writeItem(bus, id, 112, 10, 4);
  }
  // Example 15's Reboot ID 0, at reply level 2: the status (empty, OK) comes before the restart.
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 00 03 00 08 2C DA")).replies,
            fromHex("FF FF FD 00 00 04 00 55 00 DA 8C"));
  EXPECT_FALSE(bus.servo(0).torqueOn());
  EXPECT_EQ(readItem(bus, 0, 64, 1), 0);
  EXPECT_EQ(readItem(bus, 0, 84, 2), 850);  // factory gain again
  EXPECT_EQ(readItem(bus, 0, 112, 4), 0);
  EXPECT_EQ(readItem(bus, 0, 68, 1), 2);
  EXPECT_EQ(readItem(bus, 0, 31, 1), 70);
  for (std::size_t i = 1; i < 12; ++i) {
    EXPECT_TRUE(bus.servo(i).torqueOn()) << i;  // one servo's reboot leaves the rest standing
    EXPECT_EQ(bus.servo(i).positionPGain(), 1024);
  }
  // At reply level 1 a reboot is not answered.
  writeItem(bus, 3, 68, 1, 1);
  dxl::PacketParser parser;
  parser.feed(dxl::reboot(3));
  EXPECT_TRUE(bus.handle(*parser.next()).replies.empty());
  EXPECT_EQ(bus.servo(3).statusReturnLevel(), 2);
}

TEST(EmulatedServoBus, AnArmedHardwareErrorShutsDownThatServoAlone) {
  EmulatedServoBus bus = dyretBus();
  for (std::uint8_t id = 0; id < 12; ++id)
    writeItem(bus, id, 64, 1, 1);
  bus.servo(4).raiseHardwareError(mx::kOverloadError);  // armed by the default Shutdown, 52
  EXPECT_FALSE(bus.servo(4).torqueOn());
  for (std::size_t i = 0; i < 12; ++i) {
    if (i != 4) {
      EXPECT_TRUE(bus.servo(i).torqueOn()) << i;
    }
  }
  // Its replies carry the alert bit; the torque stays off until a reboot.
  EXPECT_EQ(bus.handle(packetOf("FF FF FD 00 04 06 00 03 40 00 01 8B 63")).replies,
            fromHex("FF FF FD 00 04 04 00 55 80 3A 8E"));
  EXPECT_FALSE(bus.servo(4).torqueOn());
  EXPECT_EQ(readItem(bus, 4, 70, 1), 0x20);
  // An error the Shutdown item does not arm (encoder, 0x08) leaves the torque on.
  bus.servo(5).raiseHardwareError(mx::kMotorEncoderError);
  EXPECT_TRUE(bus.servo(5).torqueOn());
  dxl::PacketParser parser;
  parser.feed(dxl::reboot(4));
  bus.handle(*parser.next());
  EXPECT_EQ(readItem(bus, 4, 70, 1), 0);
  EXPECT_EQ(writeItem(bus, 4, 64, 1, 1), 0);
  EXPECT_TRUE(bus.servo(4).torqueOn());
}

TEST(EmulatedServoBus, AnOverheatedServoShutsItselfDown) {
  EmulatedServoBus bus = dyretBus();
  writeItem(bus, 7, 64, 1, 1);
  ServoMeasurement hot;
  hot.temperature = 81;  // over the 80 C limit
  bus.servo(7).measure(hot);
  EXPECT_EQ(bus.servo(7).hardwareError(), mx::kOverheatingError);
  EXPECT_FALSE(bus.servo(7).torqueOn());
}

}  // namespace
}  // namespace dyret::hw
