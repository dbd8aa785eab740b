// A supervised evaluation of the simulated robot, operator scripted, through the protocol runner:
// a scored walk there and back gives the same bits as the supervisor's own walk loop it replaced
// (digest taken from that loop, commit b99c33b). A fall (p2-extended at 10 V, scored as fallen
// after one retry) differs from that loop on purpose: the fall rule now reads every IMU sample of
// a period, not only its last, so the first fall is seen one sample earlier (0.60 rad at 1.41 s
// instead of 0.66), and its reason says when and where; the digest was retaken then.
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
                                 double voltage_v = kNominalSupplyV) {
  const RobotModel& model = test::dyretModel();
  SimulatedRobot robot(model, *findSurfacePreset("lab-carpet"), voltage_v, 4);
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
  EXPECT_EQ(digest(s), 0x8628a6eb5eb87fb4ULL) << std::hex << digest(s);
}

TEST(Supervisor, AFallIsRetriedThenScoredAsFallenWithTheSameBitsAsBefore) {
  const Supervised s = superviseInSimulation(test::preset("p2-extended"), "p3", 10.0);
  ASSERT_EQ(s.result.status, EvaluationStatus::kFell) << s.result.reason;
  EXPECT_DOUBLE_EQ(s.result.stability, -1.0);
  EXPECT_EQ(s.result.reason.rfind("tilted ", 0), 0U) << s.result.reason;
  EXPECT_NE(s.result.reason.find(" s while settling"), std::string::npos) << s.result.reason;
  ASSERT_EQ(s.transcript.size(), 2U);
  EXPECT_EQ(s.transcript[0].rfind("after_fall: retry", 0), 0U) << s.transcript[0];
  EXPECT_EQ(digest(s), 0x2a9cd6beff1cea14ULL) << std::hex << digest(s);
}

}  // namespace
}  // namespace dyret::hw
