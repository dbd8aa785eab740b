#include "engine/model/morphology.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(Morphology, DefaultsToShortestLegs) {
  const Morphology m;
  for (Leg leg : kAllLegs) {
    EXPECT_EQ(m.leg(leg), (LegExtension{0.0, 0.0}));
  }
  EXPECT_TRUE(m.isUniform());
}

TEST(Morphology, TallIsEightyPercentOfBothRanges) {
  const Morphology tall = Morphology::fractionOfRange(0.8, MorphologyLimits{});
  EXPECT_DOUBLE_EQ(tall.leg(Leg::kBackLeft).femur_mm, 40.0);
  EXPECT_DOUBLE_EQ(tall.leg(Leg::kBackLeft).tibia_mm, 76.0);
}

TEST(Morphology, RejectsValuesOutsideTheLimitsNamingTheLeg) {
  const MorphologyLimits limits;
  EXPECT_NO_THROW(Morphology::uniform(50.0, 95.0, limits));
  EXPECT_THROW(Morphology::uniform(50.1, 0.0, limits), ConfigError);
  EXPECT_THROW(Morphology::uniform(0.0, -1.0, limits), ConfigError);
  EXPECT_THROW(Morphology::uniform(std::nan(""), 0.0, limits), ConfigError);
  std::array<LegExtension, 4> legs{};
  legs[2].tibia_mm = 100.0;
  try {
    Morphology::perLeg(legs, limits);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leg BR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tibia"), std::string::npos) << e.what();
  }
}

TEST(Morphology, PerLegValuesAreKept) {
  std::array<LegExtension, 4> legs = {LegExtension{1, 2}, LegExtension{3, 4}, LegExtension{5, 6},
                                      LegExtension{7, 8}};
  const Morphology m = Morphology::perLeg(legs, MorphologyLimits{});
  EXPECT_FALSE(m.isUniform());
  EXPECT_EQ(m.leg(Leg::kBackRight), (LegExtension{5, 6}));
}

TEST(MorphologyLimits, ComeFromTheModel) {
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  const MorphologyLimits limits = MorphologyLimits::fromModel(model);
  EXPECT_NEAR(limits.femur.max_mm, 50.0, 1e-9);
  EXPECT_NEAR(limits.tibia.max_mm, 95.0, 1e-9);
  EXPECT_NEAR(limits.femur.min_mm, 0.0, 1e-9);
}

}  // namespace
}  // namespace dyret
