#include "engine/io/surface_file.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace dyret {
namespace {

const std::string kGood =
    "format: dyret-surface/1\nname: wet-grass\nfriction: 0.5\ncontact_stiffness_n_per_m: 2.0e4\n"
    "contact_damping_n_s_per_m: 800\nroughness_rms_m: 0.004\n";

TEST(SurfaceFile, ReadsAllFields) {
  const Surface s = parseSurfaceFile(kGood, "grass.yaml");
  EXPECT_EQ(s.name, "wet-grass");
  EXPECT_DOUBLE_EQ(s.friction, 0.5);
  EXPECT_DOUBLE_EQ(s.contact_stiffness_n_per_m, 2.0e4);
  EXPECT_DOUBLE_EQ(s.roughness_rms_m, 0.004);
  EXPECT_DOUBLE_EQ(s.roughness_wavelength_m, 0.1);
  EXPECT_DOUBLE_EQ(s.restitution, 0.0);
}

TEST(SurfaceFile, BadFilesNameTheLineAndKey) {
  const struct {
    std::string text;
    std::string expected;
  } cases[] = {
      {"", "s.yaml: the file is empty"},
      {"format: dyret-surface/2\n", "s.yaml:1: format: unknown format version"},
      {kGood + "colour: green\n", "s.yaml:7: colour: unknown key"},
      {"format: dyret-surface/1\nname: x\nfriction: -1\ncontact_stiffness_n_per_m: 1e4\n"
       "contact_damping_n_s_per_m: 1\n",
       "s.yaml:3: friction: -1 is outside"},
      {"format: dyret-surface/1\nname: x\nfriction: grippy\n",
       "s.yaml:3: friction: expected a number"},
      {"format: dyret-surface/1\nname: x\nfriction: 1\n",
       "s.yaml:1: contact_stiffness_n_per_m: missing"},
  };
  for (const auto& c : cases) {
    try {
      parseSurfaceFile(c.text, "s.yaml");
      ADD_FAILURE() << c.expected;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.expected, 0), 0U) << e.what();
    }
  }
}

TEST(SurfaceFile, ResolvesPresetsAndRejectsUnknownNames) {
  EXPECT_EQ(resolveSurface("ice").name, "ice");
  EXPECT_THROW(resolveSurface("lava"), ConfigError);
}

}  // namespace
}  // namespace dyret
