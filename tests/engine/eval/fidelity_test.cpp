#include "engine/eval/fidelity.h"

#include <gtest/gtest.h>

#include "engine/eval/calibration.h"
#include "engine/io/calibration_file.h"
#include "engine/io/measurements_file.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/evaluation_fixtures.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

/// Two cells of one condition: the base and the extended gait on short legs, the extended
/// measured faster (as on the robot).
MeasuredWalks twoCells() {
  MeasuredWalks walks;
  walks.robot = RobotRevision{};
  walks.protocol = "p4";
  MeasuredCell base;
  base.condition = "carpet";
  base.label = "base";
  base.candidate = test::preset("p2-base");
  base.surface = test::labCarpet().surface;
  base.voltage_v = 15.0;
  base.n = 10;
  base.mean_m_per_min = 3.0;
  base.min_m_per_min = 2.9;
  base.max_m_per_min = 3.1;
  MeasuredCell extended = base;
  extended.label = "extended";
  extended.candidate = test::preset("p2-extended");
  extended.mean_m_per_min = 5.0;
  extended.min_m_per_min = 4.8;
  extended.max_m_per_min = 5.2;
  walks.cells = {base, extended};
  return walks;
}

TEST(Fidelity, ComparesEachCellAndEachPairsOrder) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  const FidelityReport r = measureFidelity(test::dyretModel(), twoCells(), noisy, 3, 2);
  ASSERT_EQ(r.cells.size(), 2U);
  for (const CellFidelity& c : r.cells) {
    ASSERT_EQ(c.speeds.size(), 3U);
    EXPECT_LT(c.min, c.max) << c.label << ": the noise seeds spread the walks";
    EXPECT_DOUBLE_EQ(c.rel_err, (c.mean - c.measured_mean) / c.measured_mean);
    EXPECT_DOUBLE_EQ(c.spread_ratio, (c.max - c.min) / (c.measured_max - c.measured_min));
  }
  // Each cell is read against its gait's stance speed: the presets' 20 % lift (within 1 %).
  EXPECT_NEAR(r.cells[0].stance_speed_m_per_min, 185.0 * 0.275 / 0.8 * 0.06, 0.04);
  EXPECT_NEAR(r.cells[1].stance_speed_m_per_min, 215.0 * 0.35 / 0.8 * 0.06, 0.06);
  ASSERT_EQ(r.pairs.size(), 1U);
  const PairFidelity& p = r.pairs[0];
  EXPECT_EQ(p.faster, "extended");
  EXPECT_EQ(p.slower, "base");
  EXPECT_FALSE(p.measured_ranges_overlap);
  EXPECT_EQ(p.simulated_same_order, r.cells[1].mean > r.cells[0].mean);
  // Three against three, all apart: the smallest two-sided exact p is 0.1 (one pair: no Holm).
  EXPECT_NEAR(p.p_value, 0.1, 1e-12);
  EXPECT_EQ(p.p_holm, p.p_value);
  EXPECT_FALSE(p.significant);
  EXPECT_EQ(r.worst_abs_rel_err,
            std::max(std::abs(r.cells[0].rel_err), std::abs(r.cells[1].rel_err)));
}

TEST(Fidelity, TheFiguresDoNotDependOnTheThreads) {
  EvaluationEnvironment noisy;
  noisy.noise.enabled = true;
  MeasuredWalks walks = twoCells();
  walks.cells.resize(1);
  const FidelityReport one = measureFidelity(test::dyretModel(), walks, noisy, 2, 1);
  const FidelityReport two = measureFidelity(test::dyretModel(), walks, noisy, 2, 2);
  EXPECT_EQ(one.cells[0].speeds, two.cells[0].speeds);
}

// The shipped calibration is what makes dyret-2018 the robot of P2 on lab carpet: with it (at 3
// of the README's 10 seeds) every lab cell walks within 30 % of the robot (README: -11.5 to
// +27.4 % at 10 seeds), none falls, and both voltages keep the measured order of all three pairs.
TEST(Fidelity, TheShippedP2CalibrationPutsTheLabCellsNearTheRobot) {
  MeasuredWalks walks = loadMeasurements(test::resources() / "calibration" / "p2-measured.yaml");
  const Calibration calibration =
      loadCalibration(test::resources() / "calibration" / "p2-lab-carpet.yaml");
  EXPECT_EQ(calibration.robot, walks.robot.name);
  std::vector<MeasuredCell> lab;
  for (MeasuredCell cell : walks.cells) {
    if (cell.surface.name == "lab-carpet") {
      applyCalibration(calibration, cell.surface);
      lab.push_back(cell);
    }
  }
  ASSERT_EQ(lab.size(), 6U);
  walks.cells = lab;
  EvaluationEnvironment environment;
  environment.noise.enabled = true;
  applyCalibration(calibration, environment.sim);
  const FidelityReport r =
      measureFidelity(loadRobotModel(walks.robot.urdfPath()), walks, environment, 3, 2);
  for (const CellFidelity& cell : r.cells) {
    EXPECT_LT(std::abs(cell.rel_err), 0.30) << cell.condition << ", " << cell.label;
    EXPECT_EQ(cell.falls, 0) << cell.condition << ", " << cell.label;
  }
  ASSERT_EQ(r.pairs.size(), 6U);
  for (const PairFidelity& pair : r.pairs) {
    EXPECT_TRUE(pair.simulated_same_order)
        << pair.condition << ": " << pair.faster << " > " << pair.slower;
  }
}

}  // namespace
}  // namespace dyret
