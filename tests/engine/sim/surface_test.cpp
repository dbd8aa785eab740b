#include "engine/sim/surface.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(Surface, PresetsExistAndDiffer) {
  for (const char* name : {"lab-carpet", "soft-carpet", "concrete", "ice", "sand", "gravel"}) {
    const auto surface = findSurfacePreset(name);
    ASSERT_TRUE(surface.has_value()) << name;
    EXPECT_GT(surface->friction, 0.0);
    EXPECT_GT(surface->contact_stiffness_n_per_m, 0.0);
  }
  EXPECT_LT(findSurfacePreset("ice")->friction, findSurfacePreset("concrete")->friction);
  EXPECT_LT(findSurfacePreset("soft-carpet")->contact_stiffness_n_per_m,
            findSurfacePreset("lab-carpet")->contact_stiffness_n_per_m);
  EXPECT_GT(findSurfacePreset("gravel")->roughness_rms_m, 0.0);
  EXPECT_FALSE(findSurfacePreset("lava").has_value());
}

}  // namespace
}  // namespace dyret
