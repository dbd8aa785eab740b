#include "engine/io/gait_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const char* kPresets[] = {
    "p2-base",        "p2-extended", "p2-base-tall", "p4-conservative", "conservative-individual",
    "p1-evolved-fast"};

TEST(GaitFile, ReadsTheBaseGaitExample) {
  const GaitFile file = loadGaitFile(test::gaitPreset("p2-base"));
  ASSERT_TRUE(std::holds_alternative<HighLevelGait>(file.gait));
  EXPECT_EQ(std::get<HighLevelGait>(file.gait), HighLevelGait{});
  EXPECT_EQ(file.morphology, Morphology{});
  EXPECT_FALSE(file.ground_height.has_value());
  EXPECT_FALSE(file.provenance.has_value());
}

TEST(GaitFile, ReadsTheVariableComplexityPresets) {
  const GaitFile conservative = loadGaitFile(test::gaitPreset("p4-conservative"));
  EXPECT_EQ(std::get<VariableComplexityGait>(conservative.gait), VariableComplexityGait{});
  const GaitFile individual = loadGaitFile(test::gaitPreset("conservative-individual"));
  const auto& g = std::get<VariableComplexityGait>(individual.gait);
  EXPECT_DOUBLE_EQ(g.ground_back_y_mm, -80);
  EXPECT_EQ(g.air2_mm, Eigen::Vector3d(0, -15, 100));
  EXPECT_DOUBLE_EQ(g.wag_amplitude_y_mm, 75);
  EXPECT_EQ(individual.ground_height, GroundHeightRule::dyret2019());
  const GaitFile tall = loadGaitFile(test::gaitPreset("p2-base-tall"));
  EXPECT_DOUBLE_EQ(tall.morphology.leg(Leg::kBackLeft).tibia_mm, 76.0);
}

GaitFile richFile() {
  GaitFile file;
  VariableComplexityGait gait;
  gait.air1_mm = {1.0 / 3.0, 71.123456789012345, 33.3};
  gait.frequency_hz = 0.7000000000000001;
  gait.wag_phase = -1.2345678901234567;
  file.gait = gait;
  std::array<LegExtension, 4> legs = {LegExtension{0.1, 95}, LegExtension{12.5, 20},
                                      LegExtension{50, 0}, LegExtension{33.333333333333336, 1e-7}};
  file.morphology = Morphology::perLeg(legs, MorphologyLimits{});
  file.ground_height = GroundHeightRule::fixed(-512.25);
  file.provenance = Provenance{"runs/p3 \"a\".db",
                               17,
                               3,
                               {{"speed_m_per_min", 4.25}, {"stability", -0.123456789}},
                               "2026-12-14T01:02:03Z",
                               "dyret-workbench 0.1.0"};
  return file;
}

TEST(GaitFile, YamlAndJsonRoundTripsLoseNothing) {
  for (const GaitFile& file : {richFile(), loadGaitFile(test::gaitPreset("p2-base"))}) {
    for (GaitFormat format : {GaitFormat::kYaml, GaitFormat::kJson}) {
      const std::string text = formatGaitFile(file, format);
      const GaitFile back = parseGaitFile(text, "round-trip");
      EXPECT_EQ(back, file) << text;
      // Writing again gives the same text.
      EXPECT_EQ(formatGaitFile(back, format), text);
    }
  }
}

TEST(GaitFile, PresetsRoundTripThroughEveryFormat) {
  for (const char* name : kPresets) {
    GaitFile file = loadGaitFile(test::gaitPreset(name));
    for (GaitFormat format : {GaitFormat::kYaml, GaitFormat::kJson}) {
      EXPECT_EQ(parseGaitFile(formatGaitFile(file, format), name), file) << name;
    }
    // The robot's configuration carries neither the robot, the ground rule nor the provenance.
    const GaitFile ros = parseGaitFile(formatGaitFile(file, GaitFormat::kDyretRos), name);
    file.robot.reset();
    file.ground_height.reset();
    file.provenance.reset();
    EXPECT_EQ(ros, file) << name;
  }
}

TEST(GaitFile, MorphologyIsANumberOrFourNumbers) {
  const std::string text = formatGaitFile(richFile(), GaitFormat::kYaml);
  EXPECT_NE(text.find("femur_extension_mm: [0.1, 12.5, 50, 33.333333333333336]"), std::string::npos)
      << text;
  const std::string uniform =
      formatGaitFile(loadGaitFile(test::gaitPreset("p2-base")), GaitFormat::kYaml);
  EXPECT_NE(uniform.find("femur_extension_mm: 0\n"), std::string::npos) << uniform;
}

TEST(GaitFile, SavesAtomicallyAndReadsBack) {
  const auto dir = test::scratchDir("gait-save");
  const GaitFile file = richFile();
  saveGaitFile(file, dir / "g.yaml", GaitFormat::kYaml);
  saveGaitFile(file, dir / "g.json", GaitFormat::kJson);
  EXPECT_EQ(loadGaitFile(dir / "g.yaml"), file);
  EXPECT_EQ(loadGaitFile(dir / "g.json"), file);
  EXPECT_FALSE(std::filesystem::exists(dir / "g.yaml.tmp"));
  EXPECT_THROW(saveGaitFile(file, dir / "no-such-dir" / "g.yaml", GaitFormat::kYaml), ConfigError);
}

TEST(GaitFile, FormatNames) {
  EXPECT_EQ(parseGaitFormat("yaml"), GaitFormat::kYaml);
  EXPECT_EQ(parseGaitFormat("dyret-ros"), GaitFormat::kDyretRos);
  EXPECT_FALSE(parseGaitFormat("xml").has_value());
}

}  // namespace
}  // namespace dyret
