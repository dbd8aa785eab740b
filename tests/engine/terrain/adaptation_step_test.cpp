#include "engine/terrain/adaptation_step.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

std::array<CotPrediction, 25> mapOf(const std::array<double, 25>& cot) {
  std::array<CotPrediction, 25> map;
  for (std::size_t i = 0; i < 25; ++i) {
    map[i].cot = cot[i];
    map[i].samples = 10;
  }
  return map;
}

// Rows are tibia indices 0..4, columns femur indices 0..4 (index = femur + 5 · tibia).
const std::array<double, 25> kBowl = {5.0, 4.8, 4.6, 4.7, 4.9,  //
                                      4.8, 4.4, 4.2, 4.3, 4.6,  //
                                      4.6, 4.1, 3.9, 4.0, 4.4,  //
                                      4.7, 4.3, 4.0, 4.2, 4.5,  //
                                      5.0, 4.6, 4.4, 4.5, 4.8};

TEST(AdaptationStep, MovesToTheBestNeighbourWhenItBeatsTheMeasuredWalk) {
  const auto map = mapOf(kBowl);
  EXPECT_EQ(nextCell({0, 0}, map, 5.0), (GridCell{1, 1}));  // 4.4, diagonal
  EXPECT_EQ(nextCell({1, 1}, map, 4.4), (GridCell{2, 2}));
  EXPECT_EQ(nextCell({4, 4}, map, 4.8), (GridCell{3, 3}));  // a corner has 3 neighbours
}

TEST(AdaptationStep, StaysWhenNoNeighbourIsPredictedBelowTheMeasuredWalk) {
  const auto map = mapOf(kBowl);
  EXPECT_EQ(nextCell({2, 2}, map, 3.9), (GridCell{2, 2}));  // the bottom of the bowl
  // Measured better than any neighbour is predicted: stay, even off the bottom.
  EXPECT_EQ(nextCell({0, 0}, map, 4.0), (GridCell{0, 0}));
}

TEST(AdaptationStep, NeverChoosesACellTheMapKnowsNothingOf) {
  auto map = mapOf(kBowl);
  map[GridCell{1, 1}.index()] = CotPrediction{};  // no walks there
  map[GridCell{1, 1}.index()].cot = 0.0;
  EXPECT_EQ(nextCell({0, 0}, map, 5.0), (GridCell{0, 1}));  // 4.8 ties with {1, 0}: femur first
}

}  // namespace
}  // namespace dyret
