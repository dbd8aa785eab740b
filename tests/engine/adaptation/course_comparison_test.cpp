#include "engine/adaptation/course_comparison.h"

#include <gtest/gtest.h>

namespace dyret {
namespace {

BaselineWalk walk(int cell, const std::string& surface, std::optional<double> cot) {
  BaselineWalk w;
  w.cell = cell;
  w.surface = surface;
  w.status = cot ? "ok" : "fell";
  w.cost_of_transport = cot;
  return w;
}

/// Cell 0 is best on concrete, cell 24 on sand, cell 12 is second on both.
std::vector<BaselineWalk> twoSurfaces() {
  std::vector<BaselineWalk> walks;
  for (int cell = 0; cell < 25; ++cell) {
    const double concrete = cell == 0 ? 8.0 : cell == 12 ? 9.0 : 12.0;
    const double sand = cell == 24 ? 8.0 : cell == 12 ? 9.0 : 13.0;
    walks.push_back(walk(cell, "concrete", concrete));
    walks.push_back(walk(cell, "sand", sand));
  }
  return walks;
}

TEST(CourseComparison, TheStaticCellIsBestOnAverageOverTheSurfaces) {
  EXPECT_EQ(bestStaticCell(twoSurfaces()), (GridCell::ofIndex(12)));
}

TEST(CourseComparison, ACellThatFellSomewhereIsNoStaticCell) {
  std::vector<BaselineWalk> walks = twoSurfaces();
  walks.push_back(walk(12, "sand", std::nullopt));
  // Cell 24 averages 10, cell 0 10.5, the others 12.5.
  EXPECT_EQ(bestStaticCell(walks), (GridCell::ofIndex(24)));
  EXPECT_FALSE(bestStaticCell({walk(3, "sand", std::nullopt)}));
}

TEST(CourseComparison, TheOracleHasEachSurfacesBestCell) {
  std::vector<BaselineWalk> walks = twoSurfaces();
  walks.push_back(walk(0, "concrete", 7.0));        // two walks: the mean counts
  walks.push_back(walk(24, "sand", std::nullopt));  // a fall rules cell 24 out on sand
  const OracleCells oracle = bestCellPerSurface(walks);
  EXPECT_EQ(oracle.at("concrete"), (GridCell::ofIndex(0)));
  EXPECT_EQ(oracle.at("sand"), (GridCell::ofIndex(12)));
}

TEST(CourseComparison, UnseenSurfacesAreThoseTheBaselineNeverWalked) {
  const std::vector<Surface> unseen =
      unseenSurfaces(twoSurfaces(), {*findSurfacePreset("sand"), *findSurfacePreset("grass"),
                                     *findSurfacePreset("grass"), *findSurfacePreset("concrete")});
  ASSERT_EQ(unseen.size(), 1U);
  EXPECT_EQ(unseen[0].name, "grass");
}

}  // namespace
}  // namespace dyret
