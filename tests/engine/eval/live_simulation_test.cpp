#include "engine/eval/live_simulation.h"

#include <gtest/gtest.h>

#include "engine/model/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

const RobotModel& dyretModel() {
  static const RobotModel model = loadRobotModel(test::bundledUrdf());
  return model;
}

TEST(Simulation, WalksAndReportsLiveFigures) {
  Simulation sim(dyretModel(), Candidate{}, *findSurfacePreset("lab-carpet"));
  EXPECT_EQ(sim.advance(8.0), static_cast<int>(1.0 / sim.tickS()));  // at most 1 s per call
  for (int i = 0; i < 11; ++i) {
    sim.advance(1.0);  // about 5 s of stepping to the start pose, then walking
  }
  const LiveReadout r = sim.readout();
  EXPECT_NEAR(r.time_s, 12.0, 0.05);
  EXPECT_FALSE(r.fallen);
  EXPECT_GT(r.speed_m_per_min, 1.0);
  EXPECT_LT(r.stability, 0.0);
  ASSERT_TRUE(r.cost_of_transport.has_value());
  const SceneSnapshot scene = sim.snapshot();
  EXPECT_FALSE(scene.shapes.empty());
  EXPECT_GT(scene.foot_traces[0].size(), 10U);
  EXPECT_GT(scene.base_pose.translation().y(), 0.05);
}

TEST(Simulation, PauseStepSpeedAndReset) {
  Simulation sim(dyretModel(), Candidate{}, *findSurfacePreset("lab-carpet"));
  sim.setPaused(true);
  EXPECT_EQ(sim.advance(0.5), 0);
  sim.stepTick();
  EXPECT_NEAR(sim.timeS(), sim.tickS(), 1e-9);
  sim.setPaused(false);
  sim.setSpeedFactor(2.0);
  EXPECT_EQ(sim.advance(0.2), static_cast<int>(std::round(0.4 / sim.tickS())));
  sim.setSpeedFactor(100.0);
  EXPECT_DOUBLE_EQ(sim.speedFactor(), 8.0);
  sim.reset();
  EXPECT_DOUBLE_EQ(sim.timeS(), 0.0);
}

// At 30 Hz on 4 ms steps the ticks last 8, 9, 8 ... steps from the world's start; a world built
// anew (reset, another surface) starts that count again, as a fresh simulation does.
TEST(Simulation, AWorldBuiltAnewStartsTheControlTicksAgain) {
  SimConfig config;
  config.control_rate_hz = 30.0;
  config.time_step_s = 0.004;
  Simulation sim(dyretModel(), Candidate{}, *findSurfacePreset("lab-carpet"), config);
  sim.stepTick();
  EXPECT_NEAR(sim.timeS(), 8 * 0.004, 1e-9);
  sim.reset();
  sim.stepTick();
  EXPECT_NEAR(sim.timeS(), 8 * 0.004, 1e-9);
  sim.stepTick();
  EXPECT_NEAR(sim.timeS(), 17 * 0.004, 1e-9);
  sim.setSurface(*findSurfacePreset("concrete"));
  sim.stepTick();
  EXPECT_NEAR(sim.timeS(), 8 * 0.004, 1e-9);
}

TEST(Simulation, LegLengthsMoveAtAboutOneMillimetrePerSecond) {
  Simulation sim(dyretModel(), Candidate{}, *findSurfacePreset("lab-carpet"));
  sim.setWalking(false);
  sim.setMorphology(Morphology::uniform(20, 40, MorphologyLimits{}));
  for (int i = 0; i < 3; ++i) {
    sim.advance(1.0);
  }
  const auto ext = sim.readout().extensions;
  EXPECT_NEAR(ext[0].femur_mm, 3.0, 0.6);
  EXPECT_NEAR(ext[2].tibia_mm, 3.0, 0.6);
  EXPECT_FALSE(sim.readout().fallen);
}

TEST(Simulation, GaitChangesOnTheFlyKeepThePhase) {
  Simulation sim(dyretModel(), Candidate{}, *findSurfacePreset("lab-carpet"));
  sim.setWalking(true);
  // The legs step to the start pose one at a time, then the walk begins (at most 1 s per call).
  for (int second = 0; second < 30 && sim.phase() < 0.1; ++second) {
    sim.advance(1.0);
  }
  const double before = sim.phase();
  ASSERT_GT(before, 0.0) << "walking by now";
  HighLevelGait faster;
  faster.frequency_hz = 0.4;
  sim.setGait(faster);
  EXPECT_EQ(sim.phase(), before) << "a new gait continues where the old one was";
  const int ticks = sim.advance(1.0);
  EXPECT_NEAR(sim.phase() - before, 0.4 * ticks * sim.tickS(), 1e-9) << "at the new frequency";
  sim.setSurface(*findSurfacePreset("concrete"));
  sim.setVoltage(12.0);
  sim.advance(1.0);
  EXPECT_FALSE(sim.readout().fallen);
  EXPECT_EQ(std::get<HighLevelGait>(sim.candidate().gait).frequency_hz, 0.4);
}

}  // namespace
}  // namespace dyret
