#include "engine/io/operator_script.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/io/emulator_faults_file.h"

namespace dyret::hw {
namespace {

TEST(OperatorScript, AnswersInOrderAndPerFallOfAnIndividual) {
  ScriptedOperator op = ScriptedOperator::parse(
      "format: dyret-operator/1\nready: [auto, auto, stop]\nafter_fall: [retry, discard]\n"
      "after_problem: resume\ndistance_m: [1.5, 0.75]\n",
      "op.yaml");
  op.setEcho(false);
  EXPECT_TRUE(op.ready("a"));
  EXPECT_TRUE(op.ready("b"));
  EXPECT_FALSE(op.ready("c"));
  EXPECT_FALSE(op.ready("d"));  // the last answer repeats
  EXPECT_EQ(op.afterFall("x", 1), FallChoice::kRetry);
  EXPECT_EQ(op.afterFall("x", 2), FallChoice::kDiscard);
  EXPECT_EQ(op.afterFall("y", 1), FallChoice::kRetry);
  EXPECT_EQ(op.afterProblem("p"), ProblemChoice::kResume);
  EXPECT_EQ(op.measuredDistanceM("w"), 1.5);
  EXPECT_EQ(op.measuredDistanceM("w"), 0.75);
  EXPECT_EQ(op.transcript().size(), 10U);
}

TEST(OperatorScript, DefaultsRetryAFallOnceThenScoreIt) {
  ScriptedOperator op = ScriptedOperator::parse("format: dyret-operator/1\n", "op.yaml");
  op.setEcho(false);
  EXPECT_TRUE(op.ready("a"));
  EXPECT_EQ(op.afterFall("x", 1), FallChoice::kRetry);
  EXPECT_EQ(op.afterFall("x", 2), FallChoice::kScoreAsFallen);
  EXPECT_FALSE(op.measuredDistanceM("w").has_value());
}

TEST(OperatorScript, BadScriptsNameTheLineAndKey) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"format: dyret-operator/2\n", "format"},
      {"format: dyret-operator/1\nready: maybe\n", "ready"},
      {"format: dyret-operator/1\nafter_fall: [retry, jump]\n", "after_fall"},
      {"format: dyret-operator/1\nafter_problem: []\n", "after_problem"},
      {"format: dyret-operator/1\ndistance_m: -1\n", "distance_m"},
      {"format: dyret-operator/1\ndistance_m: far\n", "distance_m"},
      {"format: dyret-operator/1\nreddy: auto\n", "reddy"},
      {"format: dyret-operator/1\nready: {a: 1}\n", "ready"},
      {"\x01\x02binary", "op.yaml"},
  };
  for (const auto& c : cases) {
    try {
      ScriptedOperator::parse(c.text, "op.yaml");
      ADD_FAILURE() << c.text << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("op.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(EmulatorFaultsFile, ReadsEveryKind) {
  const auto faults = parseEmulatorFaults(
      "format: dyret-emulator-faults/1\nfaults:\n  - {kind: fall, at_evaluation: 3}\n"
      "  - {kind: overheat, at_evaluation: 5, servo: 4, temperature_c: 75}\n"
      "  - {kind: link_drop, at_evaluation: 7, seconds: 3}\n"
      "  - {kind: stuck_actuator, at_evaluation: 9, actuator: 1}\n"
      "  - {kind: hardware_error, at_evaluation: 11, servo: 7, bits: 32}\n",
      "f.yaml");
  ASSERT_EQ(faults.size(), 5U);
  EXPECT_EQ(faults[0].kind, EmulatorFault::Kind::kFall);
  EXPECT_EQ(faults[0].at_evaluation, 3);
  EXPECT_EQ(faults[1].temperature_c, 75.0);
  EXPECT_EQ(faults[2].seconds, 3.0);
  EXPECT_EQ(faults[3].actuator, 1);
  EXPECT_EQ(faults[4].bits, 32);
}

TEST(EmulatorFaultsFile, BadFaultsNameTheField) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"format: dyret-emulator-faults/1\nfaults: {kind: fall}\n", "faults"},
      {"format: dyret-emulator-faults/1\nfaults:\n  - {kind: flood}\n", "faults[0].kind"},
      {"format: dyret-emulator-faults/1\nfaults:\n  - {kind: fall, at_evaluation: 0}\n",
       "at_evaluation"},
      {"format: dyret-emulator-faults/1\nfaults:\n  - {kind: overheat, servo: 12}\n", "servo"},
      {"format: dyret-emulator-faults/1\nfaults:\n  - {kind: link_drop, seconds: -2}\n", "seconds"},
      {"format: dyret-emulator-faults/1\nfaults:\n  - {kind: fall, when: 3}\n", "when"},
  };
  for (const auto& c : cases) {
    try {
      parseEmulatorFaults(c.text, "f.yaml");
      ADD_FAILURE() << c.text << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dyret::hw
