// The emulated robot's devices over their real pseudo-terminals, driven by raw protocol bytes (not
// the host's classes): free-running servos each following its own goal with signed velocity and
// current, a bus that answers at once after the robot is stood up, the IMU streaming by itself.
// And the host against the emulated servos' tables: the gains the robot's node writes.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <thread>

#include "engine/hw/byte_link.h"
#include "engine/hw/dynamixel_protocol.h"
#include "engine/hw/xsens_protocol.h"
#include "engine/model/dyret_servo_gains.h"
#include "engine/model/urdf_loader.h"
#include "engine/sim/surface.h"
#include "tests/support/emulator_thread.h"
#include "tests/support/test_paths.h"

namespace dyret::hw {
namespace {

using Clock = std::chrono::steady_clock;
using test::EmulatorThread;

/// A bare Protocol 2.0 client: sends an instruction, collects the replies of `ids` in order.
class RawBus {
 public:
  explicit RawBus(const std::string& port) : link_(openLink(port, 1000000)) {}
  void send(const Bytes& packet) { link_->write(packet); }
  std::vector<dxl::Packet> exchange(const Bytes& packet, std::size_t replies, int timeout_ms,
                                    double* took_ms = nullptr) {
    link_->discardInput();
    const auto start = Clock::now();
    link_->write(packet);
    std::vector<dxl::Packet> out;
    while (out.size() < replies && Clock::now() - start < std::chrono::milliseconds(timeout_ms)) {
      Bytes in;
      link_->read(in, 5);
      parser_.feed(in);
      while (auto p = parser_.next())
        out.push_back(*p);
    }
    if (took_ms)
      *took_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return out;
  }
  std::int32_t read4(std::uint8_t id, std::uint16_t address) {
    const auto r = exchange(dxl::read(id, address, 4), 1, 200);
    return r.size() == 1 && r[0].parameters.size() == 4 ? std::int32_t(le32(r[0].parameters.data()))
                                                        : -999999;
  }

 private:
  std::unique_ptr<ByteLink> link_;
  dxl::PacketParser parser_;
};

Bytes le32Bytes(std::int32_t v) {
  Bytes b;
  putLe32(b, std::uint32_t(v));
  return b;
}

hw::EmulatorOptions freeRunning() {
  hw::EmulatorOptions options = EmulatorThread::quickRehearsal();
  options.free_running = true;
  return options;
}

std::vector<std::uint8_t> allIds() {
  std::vector<std::uint8_t> ids;
  for (std::uint8_t i = 0; i < 12; ++i)
    ids.push_back(i);
  return ids;
}

TEST(EmulatedDevices, FreeRunningServosFollowTheirOwnGoals) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model, freeRunning());
  RawBus bus(emulator.ports().servo);
  for (std::uint8_t id = 0; id < 12; ++id)
    bus.exchange(dxl::write(id, 64, {1}), 1, 200);  // torque on, one by one, at reply level 2
  // Servo 3 (front right coxa) alone gets a new goal, 0.15 rad (98 pulses) away: the foot slides
  // out sideways and the robot keeps standing on it.
  std::array<std::int32_t, 12> start{};
  for (std::uint8_t id = 0; id < 12; ++id)
    start[id] = bus.read4(id, 132);
  const std::int32_t goal = start[3] + 98;
  bus.send(dxl::write(3, 116, le32Bytes(goal)));
  std::int32_t fastest = 0;
  const auto until = Clock::now() + std::chrono::milliseconds(1500);
  while (Clock::now() < until) {
    fastest = std::max(fastest, std::abs(bus.read4(3, 128)));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_NEAR(bus.read4(3, 132), goal, 20);
  EXPECT_GT(fastest, 5);  // 0.229 rpm units: it was seen moving
  EXPECT_EQ(bus.read4(3, 116), goal);
  for (std::uint8_t id : {0, 1, 2, 4, 7, 10})
    EXPECT_NEAR(bus.read4(id, 132), start[id], 40) << int(id);  // the others hold
  // Currents are each servo's own and signed: the loaded joints push both ways.
  std::set<std::int16_t> currents;
  bool negative = false;
  const auto r = bus.exchange(dxl::syncRead(126, 2, allIds()), 12, 200);
  for (const dxl::Packet& p : r) {
    const auto c = std::int16_t(le16(p.parameters.data()));
    currents.insert(c);
    negative = negative || c < 0;
  }
  EXPECT_GT(currents.size(), 3U);
  EXPECT_TRUE(negative);
}

TEST(EmulatedDevices, TheBusAnswersAtOnceAfterTheRobotIsStoodUp) {
  // Standing the robot up (torque on for all) rebuilds the simulated robot on its ground; on
  // gravel that took tens of milliseconds while the bus waited. The SDK gives a 12-servo sync
  // read about 38 ms.
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  hw::EmulatorOptions options = EmulatorThread::quickRehearsal();
  options.surface = *findSurfacePreset("gravel");
  EmulatorThread emulator(model, options);
  RawBus bus(emulator.ports().servo);
  double slowest_ms = 0.0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    bus.send(dxl::write(dxl::kBroadcastId, 64, {0}));
    bus.send(dxl::write(dxl::kBroadcastId, 64, {1}));  // broadcast: no replies
    double took_ms = 0.0;
    const auto states = bus.exchange(dxl::syncRead(124, 23, allIds()), 12, 200, &took_ms);
    EXPECT_EQ(states.size(), 12U);
    slowest_ms = std::max(slowest_ms, took_ms);
  }
  EXPECT_LT(slowest_ms, 30.0);
}

TEST(EmulatedDevices, AnUnreadImuNeverStallsTheServoBus) {
  // Free-running, the IMU streams from power-up; a host that never opens the IMU lets its
  // terminal fill up. The bytes are lost (as on a wire), the servos still answer at once.
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model, freeRunning());
  RawBus bus(emulator.ports().servo);
  double slowest_ms = 0.0;
  const auto until = Clock::now() + std::chrono::seconds(6);
  while (Clock::now() < until) {
    double took_ms = 0.0;
    EXPECT_EQ(bus.exchange(dxl::read(3, 132, 4), 1, 200, &took_ms).size(), 1U);
    slowest_ms = std::max(slowest_ms, took_ms);
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  EXPECT_LT(slowest_ms, 30.0);
  EXPECT_GT(emulator.stopAndStats().messages_dropped_unread, 0);
}

TEST(EmulatedDevices, TheImuStreamsWhileTheBusIsIdle) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model, freeRunning());
  auto imu = openLink(emulator.ports().imu, 115200);
  imu->write(fromHex("FA FF 30 00 D1"));                                // GoToConfig
  imu->write(fromHex("FA FF C0 08 10 20 FF FF 20 30 00 64 57"));        // counter, Euler 100 Hz
  imu->write(fromHex("FA FF 10 00 F1"));                                // GoToMeasurement
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  imu->discardInput();
  xsens::MessageParser parser;
  int samples = 0;
  const auto until = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < until) {
    Bytes in;
    imu->read(in, 20);
    parser.feed(in);
    while (auto m = parser.next())
      samples += m->mid == xsens::kMtData2 ? 1 : 0;
  }
  // 100 Hz on the emulator's own clock, no servo traffic at all.
  EXPECT_GT(samples, 80);
  EXPECT_LT(samples, 120);
}

TEST(EmulatedDevices, TheHostWritesTheGainsAndRestartSpeedOfTheRobotsNode) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  EmulatorThread emulator(model);
  {
    HardwareOptions options;
    options.lockstep = true;
    HardwareRobot robot(model, emulator.ports(), options);
    robot.rebootServos();
  }
  const EmulatedServoBus& servos = emulator.stoppedServos();
  for (std::size_t i = 0; i < 12; ++i) {
    // dyret_hardware's setServoPIDs: P 8.0 x 128 = 1024 (coxa), 6.6 x 128 = 844; I, D 0.
    EXPECT_EQ(servos.servo(i).positionPGain(), i % 3 == 0 ? 1024 : 844) << i;
    EXPECT_EQ(servos.servo(i).positionIGain(), 0) << i;
    EXPECT_EQ(servos.servo(i).positionDGain(), 0) << i;
    // setLowSpeed after a restart: Profile Velocity 10.
    EXPECT_EQ(servos.servo(i).profileVelocity(), 10U) << i;
    EXPECT_EQ(servos.servo(i).statusReturnLevel(), 1) << i;
  }
}

}  // namespace
}  // namespace dyret::hw
