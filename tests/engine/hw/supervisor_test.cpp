// A supervised evaluation of the simulated robot, operator scripted, through the protocol runner:
// a scored walk there and back, and a fall retried once then scored as fallen, give the same bits
// whatever is refactored. The walk's digest was first taken from the supervisor's own walk loop
// the runner replaced (commit b99c33b); both were retaken on purpose when the servo model became
// the Dynamixel's position loop driving a DC motor (a change of physics), and the fall is now an
// unfollowable gait on dyret-2018's servos at 10 V (the P2 extended gait no longer falls there).
// Retaken again when the IMU's Euler angles became the Xsens convention (checked: the old angles
// still gave the old digests, so only the attitude samples changed), and when the URDF's masses
// moved to where the robot's Gazebo xacro puts them (a change of the robot).
#include "engine/hw/supervisor.h"

#include <gtest/gtest.h>


#include "engine/hw/simulated_robot.h"
#include "engine/io/operator_script.h"
#include "tests/support/evaluation_fixtures.h"
#include "tests/support/result_digest.h"

namespace dyret::hw {
namespace {

struct Supervised {
  EvaluationResult result;
  std::vector<std::string> events;
  std::vector<std::string> transcript;
};

Supervised superviseInSimulation(const Candidate& candidate, const char* protocol,
                                 double voltage_v = kNominalSupplyV,
                                 const LegServos& servos = kDyret2019Servos) {
  const RobotModel& model = test::dyretModel();
  SimulatedRobot robot(model, *findSurfacePreset("lab-carpet"), voltage_v, 4, servos);
  ScriptedOperator op;
  op.setEcho(false);
  SupervisorOptions options;
  options.protocol = *findProtocol(protocol);
  options.cooldown_poll_s = 0.0;
  Supervised out;
  Supervisor supervisor(robot, model, op, options,
                        [&](EventKind kind, std::int64_t, const std::string& text) {
                          out.events.push_back(std::string(eventKindName(kind)) + ": " + text);
                        });
  out.result = supervisor.evaluate(candidate, 1);
  out.transcript = op.transcript();
  return out;
}

Candidate shortBaseGait() {
  Candidate c = test::preset("p2-base");
  c.morphology = Morphology::uniform(10.0, 20.0, {});
  return c;
}

std::uint64_t digest(const Supervised& s) {
  test::Digest d;
  d.add(test::digestOf(s.result));
  for (const std::string& e : s.events) d.add(e);
  for (const std::string& t : s.transcript) d.add(t);
  return d.value();
}

TEST(Supervisor, AScoredWalkThereAndBackGivesTheSameBitsAsBefore) {
  const Supervised s = superviseInSimulation(shortBaseGait(), "p3");
  ASSERT_EQ(s.result.status, EvaluationStatus::kOk) << s.result.reason;
  EXPECT_EQ(s.result.walks.size(), 2U);
  EXPECT_GT(s.result.speed_m_per_min, 1.0);
  EXPECT_EQ(s.events.front(), "attempt: attempt 1 started");
  EXPECT_EQ(s.events.back().rfind("scored: speed ", 0), 0U) << s.events.back();
  EXPECT_EQ(digest(s), 0xcf9b8c06e6348fefULL) << std::hex << digest(s);
}

TEST(Supervisor, AFallIsRetriedThenScoredAsFallenWithTheSameBitsAsBefore) {
  Candidate unfollowable = test::unfollowableGait();
  unfollowable.morphology = Morphology{};  // no leg-length step before the walk
  const Supervised s =
      superviseInSimulation(unfollowable, "p3", 10.0, test::weakRobotAt10V().sim.servos);
  ASSERT_EQ(s.result.status, EvaluationStatus::kFell) << s.result.reason;
  EXPECT_DOUBLE_EQ(s.result.stability, -1.0);
  EXPECT_EQ(s.result.reason.rfind("tilted ", 0), 0U) << s.result.reason;
  EXPECT_NE(s.result.reason.find(" s while settling"), std::string::npos) << s.result.reason;
  // The operator is asked to start, then after each fall: retry once, then score it fallen.
  ASSERT_EQ(s.transcript.size(), 3U);
  EXPECT_EQ(s.transcript[0].rfind("ready: ", 0), 0U) << s.transcript[0];
  EXPECT_EQ(s.transcript[1].rfind("after_fall: retry (tilted ", 0), 0U) << s.transcript[1];
  EXPECT_NE(s.transcript[1].find("while walking forward"), std::string::npos) << s.transcript[1];
  EXPECT_EQ(s.transcript[2].rfind("after_fall: fallen", 0), 0U) << s.transcript[2];
  EXPECT_EQ(digest(s), 0x29fca65465ee9459ULL) << std::hex << digest(s);
}

}  // namespace
}  // namespace dyret::hw
