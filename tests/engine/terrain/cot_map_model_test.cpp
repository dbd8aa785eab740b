#include "engine/terrain/cot_map_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dyret {
namespace {

double truth(double r, double h) {
  return 2.0 + 0.03 * r - 0.01 * h + 0.0004 * r * r + 0.0002 * r * h + 0.00005 * h * h;
}

TEST(CotMapModel, ADegreeTwoPolynomialIsFoundExactly) {
  CellCotModel cell;
  for (double r : {5.0, 15.0, 30.0, 45.0}) {
    for (double h : {40.0, 70.0, 100.0}) {
      cell.add({r, h, truth(r, h)});
    }
  }
  for (const auto& [r, h] : {std::pair{10.0, 50.0}, {40.0, 90.0}, {25.0, 60.0}}) {
    const CotPrediction p = cell.predict(r, h);
    EXPECT_NEAR(p.cot, truth(r, h), 1e-6) << r << " " << h;
    EXPECT_NEAR(p.sd_mean, 0.0, 1e-5);  // no residual: no uncertainty
    EXPECT_FALSE(p.roughness_only);
    EXPECT_FALSE(p.extrapolated);
    EXPECT_EQ(p.samples, 12);
  }
  EXPECT_TRUE(cell.predict(60.0, 50.0).extrapolated);
  // Outside the features fitted (5-45, 40-100) the fit answers at the nearest fitted ones.
  EXPECT_NEAR(cell.predict(60.0, 50.0).cot, truth(45.0, 50.0), 1e-6);
  EXPECT_NEAR(cell.predict(20.0, 10.0).cot, truth(20.0, 40.0), 1e-6);
}

TEST(CotMapModel, UncertaintyShrinksWithWalksAndGrowsAwayFromThem) {
  std::mt19937_64 random(4);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> rough(5.0, 45.0), hard(40.0, 100.0);
  CellCotModel cell;
  std::vector<double> sd;
  for (int n = 1; n <= 200; ++n) {
    const double r = rough(random), h = hard(random);
    cell.add({r, h, truth(r, h) + noise(random)});
    if (n == 3) {
      EXPECT_TRUE(std::isinf(cell.predict(20, 70).sd_mean));  // three walks: nothing is fixed
    }
    if (n == 6) {
      EXPECT_TRUE(cell.predict(20, 70).roughness_only);  // six walks, six coefficients
    }
    if (n == 20 || n == 200) {
      sd.push_back(cell.predict(20, 70).sd_mean);
    }
  }
  EXPECT_LT(sd[1], sd[0]);
  const CotPrediction inside = cell.predict(20, 70);
  EXPECT_NEAR(inside.cot, truth(20, 70), 3 * inside.sd_mean + 0.01);
  // One more walk scatters with the noise (σ 0.05) about the mean.
  EXPECT_NEAR(inside.sd_walk, 0.05, 0.01);
  EXPECT_GT(cell.predict(90, 150).sd_mean, inside.sd_mean);
}

TEST(CotMapModel, WithoutHardnessTheRoughnessOnlyModelAnswersClamped) {
  CellCotModel cell;
  for (double r : {10.0, 20.0, 30.0, 40.0}) {
    cell.add({r, 0.0, 1.0 + 0.05 * r});  // hardness not sensed
  }
  const CotPrediction p = cell.predict(25.0, 0.0);
  EXPECT_TRUE(p.roughness_only);
  EXPECT_NEAR(p.cot, 2.25, 1e-6);
  // Clamped to the roughness fitted (10-40), as the robot's 1-D model is.
  EXPECT_NEAR(cell.predict(80.0, 0.0).cot, 3.0, 1e-6);
  EXPECT_NEAR(cell.predict(0.0, 0.0).cot, 1.5, 1e-6);
  // A request with hardness on a cell fitted without any falls back to roughness only.
  EXPECT_TRUE(cell.predict(25.0, 70.0).roughness_only);
}

TEST(CotMapModel, TooFewWalksForTheSurfaceFitFallBackToRoughnessOnly) {
  CellCotModel cell;
  for (double r : {10.0, 20.0, 30.0, 40.0}) {
    cell.add({r, 100.0 - r, 1.0 + 0.05 * r});  // four walks: 6 coefficients are not fixed
  }
  const CotPrediction p = cell.predict(25.0, 75.0);
  EXPECT_TRUE(p.roughness_only);
  EXPECT_NEAR(p.cot, 2.25, 1e-6);
  EXPECT_TRUE(std::isfinite(p.sd_mean));
  for (double r : {15.0, 25.0, 35.0}) {
    cell.add({r, 90.0 - r, 1.0 + 0.05 * r});
  }
  EXPECT_FALSE(cell.predict(25.0, 75.0).roughness_only);  // seven walks: the surface fit
}

TEST(CotMapModel, TheMapIsIndexedAsTheRobotsAndRefitsOneCell) {
  CotMapModel map;
  EXPECT_EQ((GridCell{3, 2}.index()), 13);
  EXPECT_EQ(GridCell::ofIndex(13), (GridCell{3, 2}));
  EXPECT_EQ((GridCell{4, 4}.femurExtensionMm()), 50.0);
  EXPECT_EQ((GridCell{4, 4}.tibiaExtensionMm()), 80.0);
  for (double r : {10.0, 20.0, 30.0, 40.0}) {
    map.add({3, 2}, {r, 0.0, 1.0 + 0.05 * r});
  }
  const auto predictions = map.predict(25.0, 0.0);
  EXPECT_NEAR(predictions[13].cot, 2.25, 1e-6);
  EXPECT_FALSE(predictions[12].known());
  EXPECT_TRUE(std::isinf(predictions[12].cot));
  map.add({3, 2}, {25.0, 0.0, 4.0});  // a new walk refits that cell
  EXPECT_GT(map.predict(25.0, 0.0)[13].cot, 2.25);
}

}  // namespace
}  // namespace dyret
