#include "engine/evo/evaluation_order.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(EvaluationOrder, GreedyNearestNeighbourFromTheShortestLegs) {
  const MorphologyLimits limits;
  const std::vector<Morphology> m = {
      Morphology::uniform(50, 90, limits), Morphology::uniform(5, 5, limits),
      Morphology::uniform(40, 80, limits), Morphology::uniform(10, 20, limits)};
  EXPECT_EQ(morphologyOrder(m, Morphology{}, false), (std::vector<int>{1, 3, 2, 0}));
  EXPECT_EQ(morphologyOrder(m, Morphology{}, true), (std::vector<int>{0, 2, 3, 1}));
}

}  // namespace
}  // namespace dyret
