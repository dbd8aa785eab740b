// The adaptation loop against a scripted robot: what it walks, when it moves its legs, and
// what it learns, for each policy.
#include "engine/adaptation/adaptation_loop.h"

#include <gtest/gtest.h>

#include <functional>

#include "engine/gait/conservative_individual.h"

namespace dyret {
namespace {

/// A course walker whose walks cost what `cot_of(femur, tibia, surface)` says: 1 m per walk
/// (0.5 m per leg-move step), the surface changes at 3 m.
class ScriptedWalker : public CourseWalker {
 public:
  std::function<double(double, double, const std::string&)> cot_of;
  std::vector<EvaluationProtocol> protocols;
  std::vector<Morphology> morphologies;

  CourseWalk walk(const GaitParams&, const Morphology& morphology,
                  const EvaluationProtocol& protocol) override {
    protocols.push_back(protocol);
    morphologies.push_back(morphology);
    CourseWalk w;
    w.distance_m = protocol.timeout_s == 5.0 ? 0.5 : 1.0;
    w.duration_s = protocol.timeout_s;
    const double femur = morphology.leg(Leg::kFrontLeft).femur_mm;
    const double tibia = morphology.leg(Leg::kFrontLeft).tibia_mm;
    w.cost_of_transport = cot_of(femur, tibia, surfaceHere());
    w.energy_j = *w.cost_of_transport * 4.5 * 9.81 * w.distance_m;
    w.roughness_mse_mm2 = surfaceHere() == "sand" ? 30.0 : 3.0;
    w.hardness = 0.0;  // the roughness-only model answers
    position_ += w.distance_m;
    return w;
  }
  double positionM() const override { return position_; }
  std::string surfaceHere() const override { return position_ < 3.0 ? "concrete" : "sand"; }

 private:
  double position_{0.0};
};

AdaptationSettings settings() {
  AdaptationSettings s;
  s.measured_walk = *findProtocol("final");
  s.course_length_m = 6.0;
  s.limits = MorphologyLimits{{0.0, 50.0}, {0.0, 95.0}};
  return s;
}

/// A map that knows every cell on concrete (r 3) and sand (r 30): longer tibias are better on
/// sand, worse on concrete.
CotMapModel knownMap() {
  CotMapModel map;
  for (int i = 0; i < 25; ++i) {
    const GridCell c = GridCell::ofIndex(i);
    for (double r : {3.0, 30.0}) {
      map.add(c, {r, 0.0, r < 10 ? 10.0 + c.tibia : 14.0 - c.tibia});
    }
  }
  return map;
}

TEST(AdaptationLoop, StaticStaysOnItsCellToTheCoursesEnd) {
  ScriptedWalker walker;
  walker.cot_of = [](double, double, const std::string&) { return 10.0; };
  const AdaptationRun run = runAdaptation(walker, AdaptationPolicy::kStatic, GridCell{2, 1},
                                          knownMap(), {}, settings(), 4.5);
  EXPECT_TRUE(run.completed);
  ASSERT_EQ(run.iterations.size(), 6U);
  for (const AdaptationIteration& it : run.iterations) {
    EXPECT_EQ(it.cell, (GridCell{2, 1}));
    EXPECT_EQ(it.transition_walks, 0);
  }
  EXPECT_DOUBLE_EQ(walker.morphologies[0].leg(Leg::kBackRight).tibia_mm, 20.0);
  EXPECT_NEAR(*run.cost_of_transport, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(run.distance_m, 6.0);
}

TEST(AdaptationLoop, AdaptiveStepsToABetterNeighbourWalkingWhileTheLegsMove) {
  ScriptedWalker walker;
  walker.cot_of = [](double, double tibia, const std::string& surface) {
    return surface == "concrete" ? 10.0 + tibia / 20.0 : 14.0 - tibia / 20.0;
  };
  const AdaptationRun run = runAdaptation(walker, AdaptationPolicy::kAdaptive, GridCell{2, 2},
                                          knownMap(), {}, settings(), 4.5);
  ASSERT_GE(run.iterations.size(), 2U);
  // On concrete the map says a shorter tibia: three neighbours tie, the first in the robot's
  // order (femur index, then tibia index) wins.
  const AdaptationIteration& first = run.iterations[0];
  EXPECT_EQ(first.surface, "concrete");
  EXPECT_EQ(first.next, (GridCell{1, 1}));
  ASSERT_TRUE(first.predicted_next_cot);
  EXPECT_LT(*first.predicted_next_cot, *first.measured.cost_of_transport);
  // 20 mm of tibia at 1 mm/s: four 5 s steps, the lengths stepping 5 mm at a time.
  EXPECT_EQ(first.transition_walks, 4);
  EXPECT_EQ(walker.protocols[1].timeout_s, 5.0);
  EXPECT_FALSE(walker.protocols[1].walk_back);
  EXPECT_DOUBLE_EQ(walker.morphologies[1].leg(Leg::kFrontLeft).tibia_mm, 35.0);
  EXPECT_DOUBLE_EQ(walker.morphologies[1].leg(Leg::kFrontLeft).femur_mm, 25.0 - 12.5 / 4);
  EXPECT_DOUBLE_EQ(walker.morphologies[4].leg(Leg::kFrontLeft).tibia_mm, 20.0);
  EXPECT_DOUBLE_EQ(first.transition_distance_m, 2.0);
  // On sand (from 3 m) it climbs back up towards the long tibias.
  ASSERT_EQ(run.iterations.size(), 2U);
  const AdaptationIteration& on_sand = run.iterations[1];
  EXPECT_EQ(on_sand.surface, "sand");
  EXPECT_GT(on_sand.next.tibia, on_sand.cell.tibia);
  EXPECT_TRUE(run.completed);
}

TEST(AdaptationLoop, AdaptiveStaysWhenNothingIsPredictedBelowTheMeasuredCost) {
  ScriptedWalker walker;
  walker.cot_of = [](double, double, const std::string&) { return 1.0; };  // beats every cell
  const AdaptationRun run = runAdaptation(walker, AdaptationPolicy::kAdaptive, GridCell{2, 2},
                                          knownMap(), {}, settings(), 4.5);
  for (const AdaptationIteration& it : run.iterations) {
    EXPECT_EQ(it.next, (GridCell{2, 2}));
    EXPECT_FALSE(it.predicted_next_cot);
  }
}

TEST(AdaptationLoop, TheMapLearnsFromEachWalkButTheCallersStaysAsItWas) {
  ScriptedWalker walker;
  walker.cot_of = [](double, double, const std::string&) { return 1.0; };
  const CotMapModel map = knownMap();
  runAdaptation(walker, AdaptationPolicy::kAdaptive, GridCell{2, 2}, map, {}, settings(), 4.5);
  EXPECT_EQ(map.cell(GridCell{2, 2}).samples().size(), 2U);
}

TEST(AdaptationLoop, TheOracleStandsOnEachSurfacesBestCellAtNoCost) {
  ScriptedWalker walker;
  walker.cot_of = [](double, double, const std::string&) { return 10.0; };
  const OracleCells oracle{{"concrete", GridCell{0, 0}}, {"sand", GridCell{4, 4}}};
  const AdaptationRun run = runAdaptation(walker, AdaptationPolicy::kOracle, GridCell{2, 2},
                                          knownMap(), oracle, settings(), 4.5);
  ASSERT_EQ(run.iterations.size(), 6U);
  EXPECT_EQ(run.iterations[0].cell, (GridCell{0, 0}));
  EXPECT_EQ(run.iterations[2].next, (GridCell{4, 4}));  // at 3 m the sand begins
  EXPECT_EQ(run.iterations[3].cell, (GridCell{4, 4}));
  EXPECT_EQ(walker.morphologies.size(), 6U);  // no walks while the legs move
}

TEST(AdaptationLoop, ARobotThatMakesNoHeadwayStops) {
  class Stuck : public ScriptedWalker {
    CourseWalk walk(const GaitParams&, const Morphology&, const EvaluationProtocol&) override {
      CourseWalk w;
      w.fell = true;
      return w;
    }
  } walker;
  const AdaptationRun run = runAdaptation(walker, AdaptationPolicy::kAdaptive, GridCell{2, 2},
                                          knownMap(), {}, settings(), 4.5);
  EXPECT_EQ(run.iterations.size(), 3U);
  EXPECT_EQ(run.falls, 3);
  EXPECT_FALSE(run.completed);
  EXPECT_FALSE(run.cost_of_transport);
}

}  // namespace
}  // namespace dyret
