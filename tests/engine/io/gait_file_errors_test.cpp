// Table test: every kind of bad gait file gives one line naming the file, the line and the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/gait_file.h"

namespace dyret {
namespace {

const std::string kHeader = "format: dyret-gait/1\ncontroller: high_level\n";
const std::string kGait =
    "gait:\n"
    "  step_length_mm: 185\n"
    "  step_height_mm: 75\n"
    "  step_smoothing_mm: 50\n"
    "  frequency_hz: 0.275\n"
    "  lift_duration: 0.2\n"
    "  wag_phase: 0.0\n"
    "  wag_amplitude_x_mm: 15\n"
    "  wag_amplitude_y_mm: 10\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

struct BadFile {
  const char* name;
  std::string text;
  std::string expected_prefix;  // "<file>:<line>: <key>"
  std::string expected_reason;
};

TEST(GaitFileErrors, NameTheFileLineAndKey) {
  const std::string good = kHeader + kGait;
  const std::vector<BadFile> cases = {
      {"empty", "", "bad.yaml", "empty"},
      {"comments only", "# nothing here\n\n", "bad.yaml", "empty"},
      {"binary", std::string("format\0\x01\x02", 9), "bad.yaml", "not a text file"},
      {"invalid utf-8", "format: \xff\xfe\n", "bad.yaml", "not a text file"},
      {"syntax error", "format: [dyret-gait/1\ncontroller: x\n", "bad.yaml:", "YAML syntax error"},
      {"top level list", "- 1\n- 2\n", "bad.yaml:1", "expected a mapping"},
      {"missing format", "controller: high_level\n" + kGait, "bad.yaml:1: format", "missing"},
      {"newer format", replaced(good, "dyret-gait/1", "dyret-gait/2"), "bad.yaml:1: format",
       "unknown format version 'dyret-gait/2'"},
      {"unknown controller", replaced(good, "high_level", "spider"), "bad.yaml:2: controller",
       "unknown controller"},
      {"unknown key", good + "colour: red\n", "bad.yaml:12: colour", "unknown key"},
      {"unknown gait key", replaced(good, "  wag_phase", "  wag_phaze"),
       "bad.yaml:9: gait.wag_phaze", "unknown key"},
      {"duplicate key",
       replaced(good, "  wag_phase: 0.0\n", "  wag_phase: 0.0\n  wag_phase: 0.1\n"),
       "bad.yaml:10: gait.wag_phase", "duplicate key"},
      {"missing key", replaced(good, "  step_height_mm: 75\n", ""),
       "bad.yaml:4: gait.step_height_mm", "missing"},
      {"string for number", replaced(good, "185", "long"), "bad.yaml:4: gait.step_length_mm",
       "expected a number, got 'long'"},
      {"quoted number", replaced(good, "185", "\"185\""), "bad.yaml:4: gait.step_length_mm",
       "expected a number"},
      {"list for number", replaced(good, "185", "[1, 2]"), "bad.yaml:4: gait.step_length_mm",
       "expected a number, got a list"},
      {"nan", replaced(good, "0.275", ".nan"), "bad.yaml:7: gait.frequency_hz", "finite"},
      {"inf", replaced(good, "0.275", "inf"), "bad.yaml:7: gait.frequency_hz", "finite"},
      {"huge", replaced(good, "0.275", "1e400"), "bad.yaml:7: gait.frequency_hz", ""},
      {"out of range", replaced(good, "185", "400"), "bad.yaml:4: gait.step_length_mm",
       "400 is outside [0, 300] mm"},
      {"lift too long", replaced(good, "lift_duration: 0.2", "lift_duration: 0.3"),
       "bad.yaml:8: gait.lift_duration", "outside [0.05, 0.2]"},
      {"zero frequency", replaced(good, "0.275", "0"), "bad.yaml:7: gait.frequency_hz", "outside"},
      {"gait not a map", kHeader + "gait: 5\n", "bad.yaml:3: gait", "expected a mapping"},
      {"morphology out of limits",
       good + "morphology: {femur_extension_mm: 60, tibia_extension_mm: 0}\n",
       "bad.yaml:12: morphology.femur_extension_mm", "outside the joint limits [0, 50] mm"},
      {"morphology per leg",
       good + "morphology: {femur_extension_mm: 0, tibia_extension_mm: [0, 0, 96, 0]}\n",
       "bad.yaml:12: morphology.tibia_extension_mm", "leg BR"},
      {"morphology three legs",
       good + "morphology: {femur_extension_mm: [1, 2, 3], tibia_extension_mm: 0}\n",
       "bad.yaml:12: morphology.femur_extension_mm", "four"},
      {"negative morphology",
       good + "morphology:\n  femur_extension_mm: -1\n  tibia_extension_mm: 0\n",
       "bad.yaml:13: morphology.femur_extension_mm", "outside"},
      {"ground height word", good + "ground_height_mm: deep\n", "bad.yaml:12: ground_height_mm",
       "'thesis' or 'dyret2019'"},
      {"ground height too high", good + "ground_height_mm: -50\n", "bad.yaml:12: ground_height_mm",
       "outside"},
      {"provenance individual text", good + "provenance: {individual: seven}\n",
       "bad.yaml:12: provenance.individual", "whole number"},
      {"provenance unknown", good + "provenance: {who: me}\n", "bad.yaml:12: provenance.who",
       "unknown key"},
      {"vc point of two",
       "format: dyret-gait/1\ncontroller: variable_complexity\ngait:\n"
       "  ground_front_y_mm: 50\n  ground_back_y_mm: -100\n  air1_mm: [0, 75]\n",
       "bad.yaml:6: gait.air1_mm", "expected [x, y, z]"},
      {"vc point out of range",
       "format: dyret-gait/1\ncontroller: variable_complexity\ngait:\n"
       "  ground_front_y_mm: 50\n  ground_back_y_mm: -100\n"
       "  air1_mm: [30, 75, 30]\n",
       "bad.yaml:6: gait.air1_mm", "x = 30 is outside [-25, 25] mm"},
      {"ros unknown parameter",
       "gaitType: highLevelSplineGait\ngaitParameterName: [stepLength, flying]\n"
       "gaitParameterValue: [185, 1]\nfemurLengths: [0]\ntibiaLengths: [0]\n",
       "bad.yaml:2: gaitParameterName[1]", "unknown highLevelSplineGait parameter 'flying'"},
      {"ros value count",
       "gaitType: highLevelSplineGait\ngaitParameterName: [stepLength]\n"
       "gaitParameterValue: [185, 1]\nfemurLengths: [0]\ntibiaLengths: [0]\n",
       "bad.yaml:3: gaitParameterValue", "2 values for 1 names"},
      {"ros gait type", "gaitType: crawl\n", "bad.yaml:1: gaitType", "unsupported gaitType"},
  };
  for (const auto& c : cases) {
    try {
      parseGaitFile(c.text, "bad.yaml");
      ADD_FAILURE() << c.name << ": expected ConfigError";
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(c.expected_prefix, 0), 0U) << c.name << ": " << message;
      EXPECT_NE(message.find(c.expected_reason), std::string::npos) << c.name << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": one line";
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.name << ": wrong exception: " << e.what();
    }
  }
}

TEST(GaitFileErrors, MissingFile) {
  try {
    loadGaitFile("/nonexistent/gait.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/gait.yaml: no such file or not readable");
  }
}

}  // namespace
}  // namespace dyret
