// A supervised evaluation of the simulated robot, operator scripted: the same bits through the
// protocol runner as through the supervisor's own walk loop it replaced (digests taken from that
// loop, commit b99c33b), for a scored walk there and back and for a fall (p2-extended at 10 V)
// scored as fallen after one retry; and the events the supervisor records on the way.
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
                        [&](const std::string& kind, std::int64_t, const std::string& text) {
                          out.events.push_back(kind + ": " + text);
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
  EXPECT_NE(s.result.reason.find("tilted"), std::string::npos) << s.result.reason;
  ASSERT_EQ(s.transcript.size(), 2U);
  EXPECT_EQ(s.transcript[0].rfind("after_fall: retry", 0), 0U) << s.transcript[0];
  EXPECT_EQ(digest(s), 0xd91a294e7d147bb4ULL) << std::hex << digest(s);
}

}  // namespace
}  // namespace dyret::hw
