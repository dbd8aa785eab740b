#include "engine/io/morphology_option.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace dyret {
namespace {

TEST(MorphologyOption, NamesAndNumbers) {
  const MorphologyLimits limits;
  EXPECT_EQ(parseMorphologyOption("short", limits), Morphology{});
  EXPECT_EQ(parseMorphologyOption("tall", limits), Morphology::uniform(40, 76, limits));
  EXPECT_EQ(parseMorphologyOption("10,20", limits), Morphology::uniform(10, 20, limits));
  const Morphology per_leg = parseMorphologyOption("1,2,3,4,5,6,7,8", limits);
  EXPECT_EQ(per_leg.leg(Leg::kBackLeft), (LegExtension{7, 8}));
}

TEST(MorphologyOption, BadTextNamesTheOption) {
  const MorphologyLimits limits;
  for (const char* bad :
       {"", "medium", "1", "1,2,3", "1,,2", "a,b", "60,0", "0,96", "nan,0", "1,2,3,4,5,6,7,800"}) {
    try {
      parseMorphologyOption(bad, limits);
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--morphology: ", 0), 0U) << e.what();
    }
  }
}

}  // namespace
}  // namespace dyret
