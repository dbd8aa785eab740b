#include "engine/io/dyret_ros_format.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(DyretRosFormat, HighLevelGaitUsesTheControllersNames) {
  GaitFile file = loadGaitFile(test::gaitPreset("p2-base"));
  const std::string text = formatDyretRos(file);
  EXPECT_NE(text.find("gaitType: highLevelSplineGait"), std::string::npos) << text;
  EXPECT_NE(text.find("gaitParameterName: [stepLength, stepHeight, smoothing, frequency, "
                      "liftDuration, wagPhase, wagAmplitude_x, wagAmplitude_y]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("gaitParameterValue: [185, 75, 50, 0.275, 0.2, 0, 15, 10]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("femurLengths: [0]"), std::string::npos) << text;
  EXPECT_NE(text.find("tibiaLengths: [0]"), std::string::npos) << text;
}

TEST(DyretRosFormat, VariableComplexityGaitAndPerLegLengths) {
  GaitFile file = loadGaitFile(test::gaitPreset("conservative-individual"));
  std::array<LegExtension, 4> legs = {LegExtension{1, 2}, LegExtension{3, 4}, LegExtension{5, 6},
                                      LegExtension{7, 8}};
  file.morphology = Morphology::perLeg(legs, MorphologyLimits{});
  const std::string text = formatDyretRos(file);
  EXPECT_NE(text.find("gaitType: lowLevelSplineGait"), std::string::npos) << text;
  EXPECT_NE(text.find("p0_x, p0_y, p1_x, p1_y, p2_x, p2_y, p2_z, p3_x"), std::string::npos);
  EXPECT_NE(text.find("[0, 50, 0, -80, 0, 50, 50, 0, -15, 100, 0, -80, 50, 0.15, 0.2, 0.05, 25, "
                      "75, 0.5, 1]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("femurLengths: [1, 3, 5, 7]"), std::string::npos) << text;
  EXPECT_NE(text.find("tibiaLengths: [2, 4, 6, 8]"), std::string::npos) << text;
}

}  // namespace
}  // namespace dyret
