#include "engine/gait/conservative_individual.h"

#include <gtest/gtest.h>

#include "engine/io/gait_file.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

TEST(ConservativeIndividual, IsTheBundledGaitFileOnTheShortestLegs) {
  const GaitFile file = loadGaitFile(test::gaitPreset("conservative-individual"));
  EXPECT_EQ(std::get<VariableComplexityGait>(file.gait), conservativeIndividual());
  EXPECT_EQ(conservativeIndividualFor(0.0, 0.0), conservativeIndividual());
  EXPECT_EQ(conservativeIndividual(0.25).frequency_hz, 0.25);
}

TEST(ConservativeIndividual, TheRobotsScalingTable) {
  // Corners, the diagonal and a few cells of getScaling, as the robot's experiments have them.
  EXPECT_EQ(conservativeSplineScaling(0, 0), 1.00);
  EXPECT_EQ(conservativeSplineScaling(0, 80), 1.12);
  EXPECT_EQ(conservativeSplineScaling(50, 0), 1.13);
  EXPECT_EQ(conservativeSplineScaling(50, 80), 1.25);
  EXPECT_EQ(conservativeSplineScaling(25, 40), 1.13);
  EXPECT_EQ(conservativeSplineScaling(12.5, 60), 1.13);
  EXPECT_EQ(conservativeSplineScaling(37.5, 20), 1.13);
  EXPECT_EQ(conservativeSplineScaling(37.5, 60), 1.19);
  // Off the grid: the robot logs an error and walks with 1.0.
  EXPECT_FALSE(conservativeSplineScaling(10, 20));
  EXPECT_FALSE(conservativeSplineScaling(62.5, 20));
  EXPECT_EQ(conservativeIndividualFor(10, 20).spline_scaling, 1.0);
}

TEST(ConservativeIndividual, LongerLegsLiftTheFeetHigher) {
  // e = (50 + 80) / 150 * 38 = 32.93 mm: half on the first and last air points, all on the middle.
  const VariableComplexityGait g = conservativeIndividualFor(50, 80);
  const double e = 130.0 / 150.0 * 38.0;
  EXPECT_DOUBLE_EQ(g.air1_mm.z(), 50.0 + e / 2);
  EXPECT_DOUBLE_EQ(g.air2_mm.z(), 100.0 + e);
  EXPECT_DOUBLE_EQ(g.air3_mm.z(), 50.0 + e / 2);
  EXPECT_EQ(g.air1_mm.y(), 50.0);  // only heights change
  EXPECT_EQ(g.ground_back_y_mm, -80.0);
  EXPECT_EQ(g.spline_scaling, 1.25);
}

}  // namespace
}  // namespace dyret
