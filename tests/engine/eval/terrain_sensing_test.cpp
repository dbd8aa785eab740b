#include "engine/eval/terrain_sensing.h"

#include <gtest/gtest.h>

#include "engine/eval/evaluation.h"
#include "engine/evo/evaluation_backend.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

EvaluationResult sensedWalk(const std::string& surface, std::uint64_t seed = 1) {
  EvaluationEnvironment environment = test::labCarpet();
  environment.surface = *findSurfacePreset(surface);
  environment.sense_terrain = true;
  return evaluateInSimulation(test::dyretModel(), test::preset("conservative-individual"),
                              *findProtocol("p4"), environment, seed);
}

TEST(TerrainSensing, TheCameraSeesRougherGroundAsRougher) {
  const EvaluationResult flat = sensedWalk("lab-carpet");
  const EvaluationResult sand = sensedWalk("sand");
  const EvaluationResult gravel = sensedWalk("gravel");
  for (const EvaluationResult* r : {&flat, &sand, &gravel}) {
    ASSERT_EQ(r->status, EvaluationStatus::kOk) << r->reason;
    ASSERT_EQ(r->walks.size(), 1U);
    ASSERT_TRUE(r->walks[0].terrain);
    // 6 frames a second over the 10 s walk, all of them with most of the image on the plane.
    EXPECT_NEAR(r->walks[0].terrain->frames, 60, 1);
    EXPECT_EQ(r->walks[0].terrain->frames_counted, r->walks[0].terrain->frames);
    ASSERT_TRUE(r->terrain_roughness_mse_mm2);
  }
  // Flat ground: only the depth noise (about 1 mm at 0.5 m); the bumps' variance on top.
  EXPECT_LT(*flat.terrain_roughness_mse_mm2, 3.0);
  EXPECT_GT(*sand.terrain_roughness_mse_mm2, 5 * *flat.terrain_roughness_mse_mm2);
  EXPECT_GT(*gravel.terrain_roughness_mse_mm2, 2 * *sand.terrain_roughness_mse_mm2);
}

TEST(TerrainSensing, TheFrontFeetCarryAboutHalfTheRobotAtTheirPeak) {
  const EvaluationResult r = sensedWalk("concrete");
  ASSERT_TRUE(r.walks[0].terrain);
  EXPECT_GT(r.walks[0].terrain->hardness_readings, 100);  // 100 Hz once the 6 s window is full
  const double weight_n = 5.2 * 9.81;
  EXPECT_GT(*r.terrain_hardness, 0.5 * weight_n);
  EXPECT_LT(*r.terrain_hardness, 5.0 * weight_n);
}

TEST(TerrainSensing, OffUnlessAskedAndTheSameBitsForTheSameSeeds) {
  const EvaluationResult plain =
      evaluateInSimulation(test::dyretModel(), test::preset("conservative-individual"),
                           *findProtocol("p4"), test::labCarpet(), 1);
  EXPECT_FALSE(plain.terrain_roughness_mse_mm2);
  EXPECT_FALSE(plain.walks[0].terrain);
  const EvaluationResult a = sensedWalk("gravel", 3);
  const EvaluationResult b = sensedWalk("gravel", 3);
  EXPECT_EQ(*a.terrain_roughness_mse_mm2, *b.terrain_roughness_mse_mm2);
  EXPECT_EQ(*a.terrain_hardness, *b.terrain_hardness);
  // Sensing changes nothing of the walk itself.
  EvaluationEnvironment unsensed = test::labCarpet();
  unsensed.surface = *findSurfacePreset("gravel");
  const EvaluationResult walked =
      evaluateInSimulation(test::dyretModel(), test::preset("conservative-individual"),
                           *findProtocol("p4"), unsensed, 3);
  EXPECT_EQ(walked.speed_m_per_min, a.speed_m_per_min);
  EXPECT_EQ(walked.energy_j, a.energy_j);
}

TEST(TerrainSummariser, CountsFramesAsTheRobotsExperimentsDid) {
  TerrainSummariser s;
  for (int i = 0; i < 29; ++i) {
    s.add({0.1 * i, RoughnessFeatures{1, 4.0, 1, 100}, 0.5, std::nullopt});
  }
  s.add({3.0, RoughnessFeatures{1, 100.0, 1, 3}, 0.01, std::nullopt});  // too few inliers
  EXPECT_EQ(s.summary().frames, 30);
  EXPECT_EQ(s.summary().frames_counted, 29);
  EXPECT_EQ(s.summary().roughness_mse_mm2, 0.0);  // fewer than 30 counted frames: 0
  s.add({3.1, RoughnessFeatures{1, 4.0, 1, 100}, 0.5, 80.0});
  s.add({3.2, std::nullopt, 0.0, 100.0});
  EXPECT_EQ(s.summary().roughness_mse_mm2, 4.0);
  EXPECT_EQ(s.summary().hardness, 90.0);
}

}  // namespace
}  // namespace dyret
