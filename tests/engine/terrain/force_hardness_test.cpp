#include "engine/terrain/force_hardness.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

TEST(ForceHardness, NothingUntilEveryLegsWindowIsFull) {
  ForceHardnessExtractor extractor(5);
  for (int sample = 0; sample < 4; ++sample) {
    for (int leg = 0; leg < 4; ++leg) {
      EXPECT_FALSE(extractor.add(leg, {1, 1, 1})) << sample << " " << leg;
    }
  }
  for (int leg = 0; leg < 3; ++leg) {
    EXPECT_FALSE(extractor.add(leg, {1, 1, 1}));  // full, but leg 3 had no new sample yet
  }
  EXPECT_TRUE(extractor.add(3, {1, 1, 1}));
  EXPECT_FALSE(extractor.add(0, {1, 1, 1}));  // the next round waits for every leg again
}

TEST(ForceHardness, EachLegsPeakOfTheAbsoluteSumOverItsWindow) {
  ForceHardnessExtractor extractor(3);
  // Leg 0 (FL) peaks at |−4| + |2| + |1| = 7 in its second sample; it leaves the window after
  // three more samples.
  const Eigen::Vector3d forces[4][5] = {{{1, 0, 0}, {-4, 2, 1}, {0, 0, 2}, {0, 0, 1}, {0, 0, 1}},
                                        {{0, 0, 3}, {0, 0, 3}, {0, 0, 3}, {0, 0, 3}, {0, 0, 3}},
                                        {{0, 0, 1}, {0, 0, 1}, {0, -9, 0}, {0, 0, 1}, {0, 0, 1}},
                                        {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 5}}};
  std::optional<HardnessFeatures> last;
  std::vector<double> fronts;
  for (int sample = 0; sample < 5; ++sample) {
    for (int leg = 0; leg < 4; ++leg) {
      if (auto f = extractor.add(leg, forces[leg][sample])) {
        last = f;
        fronts.push_back(f->front);
      }
    }
  }
  ASSERT_EQ(fronts.size(), 3U);  // after samples 3, 4 and 5
  EXPECT_EQ(fronts[0], 7.0 + 3.0);
  EXPECT_EQ(fronts[1], 7.0 + 3.0);
  EXPECT_EQ(fronts[2], 2.0 + 3.0);  // the 7 has left the window
  EXPECT_EQ(last->leg_peak[2], 9.0);
  EXPECT_EQ(last->leg_peak[3], 5.0);
  EXPECT_EQ(last->all, 2.0 + 3.0 + 9.0 + 5.0);
}

TEST(ForceHardness, TheRobotsWindowIs600Samples) {
  ForceHardnessExtractor extractor;
  int published = 0;
  for (int sample = 0; sample < 600; ++sample) {
    for (int leg = 0; leg < 4; ++leg) {
      published += extractor.add(leg, {0, 0, 10}) ? 1 : 0;
    }
  }
  EXPECT_EQ(published, 1);  // at the 600th round
  EXPECT_EQ(extractor.current()->front, 20.0);
}

}  // namespace
}  // namespace dyret
