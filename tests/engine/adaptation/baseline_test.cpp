#include "engine/adaptation/baseline.h"

#include <gtest/gtest.h>

#include "engine/model/urdf_loader.h"
#include "engine/sim/surface.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

BaselinePlan oneBox() {
  BaselinePlan plan;
  plan.robot.limits = MorphologyLimits{};  // dyret-2019's: femur 0-50, tibia 0-95 mm
  plan.surfaces = {*findSurfacePreset("concrete")};
  plan.seeds = 1;
  plan.protocol = *findProtocol("p4");
  return plan;
}

TEST(Baseline, EveryCellOnceAndAResumeWalksOnlyWhatIsMissing) {
  const auto dir = test::scratchDir("baseline-run");
  const RobotModel model = loadRobotModel(test::bundledUrdf());
  const BaselinePlan plan = oneBox();
  {
    auto store = BaselineStore::createOrResume(dir / "a.db", baselineManifest(plan));
    std::atomic<bool> stop{false};
    runBaseline(
        *store, model, plan, 2,
        [&](int done, int) {
          if (done >= 5) {
            stop = true;  // as a kill between walks
          }
        },
        &stop);
    EXPECT_LT(store->walks().size(), 25U);
  }
  auto store = BaselineStore::createOrResume(dir / "a.db", baselineManifest(plan));
  int first_report = -1;
  runBaseline(*store, model, plan, 2, [&](int done, int total) {
    EXPECT_EQ(total, 25);
    if (first_report < 0) {
      first_report = done;
    }
  });
  EXPECT_GE(first_report, 5);  // what was there is not walked again
  const auto walks = store->walks();
  ASSERT_EQ(walks.size(), 25U);
  // The same walks as a baseline made in one go on one thread.
  auto whole = BaselineStore::createOrResume(dir / "b.db", baselineManifest(plan));
  runBaseline(*whole, model, plan, 1);
  const auto reference = whole->walks();
  for (std::size_t i = 0; i < walks.size(); ++i) {
    EXPECT_EQ(walks[i].cell, reference[i].cell);
    EXPECT_EQ(walks[i].cost_of_transport, reference[i].cost_of_transport) << walks[i].cell;
    EXPECT_EQ(walks[i].roughness_mse_mm2, reference[i].roughness_mse_mm2);
    EXPECT_EQ(walks[i].status, "ok") << walks[i].cell;
    EXPECT_GT(walks[i].hardness, 0.0);
  }
  // Every upright walk is a point of its cell.
  const CotMapModel map = baselineModel(walks);
  const auto predicted = map.predict(walks[0].roughness_mse_mm2, walks[0].hardness);
  for (const auto& p : predicted) {
    EXPECT_EQ(p.samples, 1);
  }
  EXPECT_NEAR(predicted[0].cot, *walks[0].cost_of_transport, 1e-6);
}

}  // namespace
}  // namespace dyret
