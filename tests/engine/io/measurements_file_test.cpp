#include "engine/io/measurements_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(MeasurementsFile, TheShippedP2TableIsTheThesisTable) {
  const MeasuredWalks walks = loadMeasurements(test::resources() / "calibration" / "p2-measured.yaml");
  EXPECT_EQ(walks.robot.name, "dyret-2018");
  EXPECT_EQ(walks.protocol, "p3");
  ASSERT_EQ(walks.cells.size(), 12U);
  const MeasuredCell& tall_extended_10v = walks.cells[5];
  EXPECT_EQ(tall_extended_10v.condition, "lab carpet, 10 V");
  EXPECT_EQ(tall_extended_10v.label, "tall, extended");
  EXPECT_EQ(tall_extended_10v.voltage_v, 10.0);
  EXPECT_EQ(tall_extended_10v.n, 10);
  EXPECT_EQ(tall_extended_10v.mean_m_per_min, 2.326);
  EXPECT_EQ(tall_extended_10v.min_m_per_min, 1.893);
  EXPECT_EQ(tall_extended_10v.max_m_per_min, 2.647);
  // Tall on dyret-2018 is 80 % of femur 0-25 and tibia 0-95; its controller's rules.
  EXPECT_EQ(tall_extended_10v.candidate.morphology.leg(Leg::kFrontLeft), (LegExtension{20, 76}));
  EXPECT_EQ(tall_extended_10v.candidate.rear_leg_offset_mm, -30.0);
  EXPECT_EQ(walks.cells[9].surface.name, "winter-footpath");
}

std::string cellsText(const std::string& cell) {
  return "format: dyret-measurements/1\nrobot: dyret-2018\ncells:\n  - " + cell + "\n";
}

TEST(MeasurementsFile, BadFilesAreRefusedNamingTheLineAndField) {
  const auto dir = test::scratchDir("measurements");
  const std::string gait = test::gaitPreset("p2-base").string();
  const std::string good = "{condition: c, label: l, gait: " + gait +
                           ", voltage: 15, surface: lab-carpet, n: 10, mean: 3, min: 2, max: 4}";
  struct Case {
    std::string text, message;
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = cellsText(good);
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<Case> cases = {
      {replaced("dyret-measurements/1", "dyret-measurements/2"), "m.yaml:1: format"},
      {replaced("robot: dyret-2018", "robot: dyret-1999"), "m.yaml:2: robot:"},
      {replaced("voltage: 15", "voltage: 40"), "cells[0].voltage: 40 is outside"},
      {replaced("surface: lab-carpet", "surface: lava"), "cells[0].surface:"},
      {replaced("n: 10", "n: 0"), "cells[0].n: 0 is outside"},
      {replaced("mean: 3", "mean: 5"), "cells[0].mean: expected min <= mean <= max"},
      {replaced(gait, "nowhere.yaml"), "cells[0].gait:"},
      {replaced("label: l, ", ""), "cells[0].label: missing"},
      {replaced("n: 10", "n: 10, colour: red"), "colour"},
      {"format: dyret-measurements/1\nrobot: dyret-2018\ncells: []\n", "m.yaml:3: cells"},
      {replaced("label: l, ", "label: l, morphology: '40,0', "), "cells[0].morphology:"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "m.yaml") << c.text;
    try {
      loadMeasurements(dir / "m.yaml");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos)
          << error.what() << "\n  expected: " << c.message;
    }
  }
}

}  // namespace
}  // namespace dyret
