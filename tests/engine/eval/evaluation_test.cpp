#include "engine/eval/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/eval/batch_evaluator.h"
#include "engine/io/gait_file.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/evaluation_fixtures.h"
#include "tests/support/physics_engines.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::labCarpet;
using test::preset;

/// Each test walks in each engine the build has: the protocol, the fall rule, the reach rule,
/// the noise and the thread independence are the engines' shared contract.
class EvaluationOnEachEngine : public ::testing::TestWithParam<test::PhysicsSetup> {
 protected:
  /// The environment in this test's engine.
  EvaluationEnvironment in(EvaluationEnvironment environment) const {
    GetParam().applyTo(environment.sim);
    return environment;
  }
  EvaluationEnvironment onCarpet() const { return in(labCarpet()); }
};

void expectFinite(const EvaluationResult& r) {
  for (double v :
       {r.speed_m_per_min, r.stability, r.distance_m, r.duration_s, r.energy_j, r.max_tilt_rad}) {
    EXPECT_TRUE(std::isfinite(v));
  }
  if (r.cost_of_transport) {
    EXPECT_TRUE(std::isfinite(*r.cost_of_transport));
  }
}

// The P2 base gait walks on both morphologies. Its theoretical speed (step length x frequency)
// is 3.05 m/min; the feet move backwards at step length / stance time during the stance, 25 %
// faster (3.82 m/min), and that is what the simulated robot does.
TEST_P(EvaluationOnEachEngine, BaseGaitWalksForwardOnShortAndTallLegs) {
  for (const char* name : {"p2-base", "p2-base-tall"}) {
    const EvaluationResult r =
        evaluateInSimulation(dyretModel(), preset(name), *findProtocol("p3"), onCarpet(), 1);
    ASSERT_EQ(r.status, EvaluationStatus::kOk) << name << ": " << r.reason;
    expectFinite(r);
    ASSERT_EQ(r.walks.size(), 2U);
    const double stance_speed = 185.0 * 0.275 / 0.8 * 60.0 / 1000.0;
    // The foot lands while its swing still moves back, and the servos follow the stance well:
    // the body moves up to a third faster than the stance speed (the robot slips more).
    EXPECT_GT(r.speed_m_per_min, 0.85 * stance_speed) << name;
    EXPECT_LT(r.speed_m_per_min, 1.35 * stance_speed) << name;
    EXPECT_GT(r.speed_m_per_min, 0.7 * 3.05) << name;
    EXPECT_GT(r.stability, -0.5) << name;
    EXPECT_LT(r.stability, 0.0) << name;
    EXPECT_LT(r.max_tilt_rad, 0.4) << name;
    ASSERT_TRUE(r.cost_of_transport.has_value());
    EXPECT_GT(*r.cost_of_transport, 0.0);
    EXPECT_GT(r.energy_j, 0.0);
  }
}

TEST_P(EvaluationOnEachEngine, ForwardAxisProtocolMeasuresForwardProgress) {
  const EvaluationResult r =
      evaluateInSimulation(dyretModel(), preset("p2-base"), *findProtocol("p4"), onCarpet(), 1);
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.reason;
  ASSERT_EQ(r.walks.size(), 1U);
  EXPECT_GT(r.walks[0].distance_m, 0.3);  // forward, not sideways or backwards
  EXPECT_LE(r.duration_s, 10.0 + 1e-9);
}

TEST_P(EvaluationOnEachEngine, AGaitThatCannotBeFollowedFallsOrIsInvalidNeverNaN) {
  const EvaluationResult r = evaluateInSimulation(dyretModel(), test::unfollowableGait(60.0),
                                                  *findProtocol("p3"), in(test::weakRobotAt10V()), 1);
  EXPECT_NE(r.status, EvaluationStatus::kOk) << r.reason;
  EXPECT_FALSE(r.reason.empty());
  expectFinite(r);
  EXPECT_DOUBLE_EQ(r.stability, -1.0);
  EXPECT_DOUBLE_EQ(r.speed_m_per_min, 0.0);

  // A rest pose below the legs' reach is invalid before anything is simulated.
  const EvaluationResult deep = evaluateInSimulation(
      dyretModel(), Candidate{HighLevelGait{}, Morphology{}, GroundHeightRule::fixed(-700)},
      *findProtocol("p3"), onCarpet(), 1);
  EXPECT_EQ(deep.status, EvaluationStatus::kInvalid);
  EXPECT_NE(deep.reason.find("out of reach"), std::string::npos) << deep.reason;
  EXPECT_EQ(deep.sim_steps, 0);
}

// As the robot's controller: a control period whose pose is out of reach is skipped (the servos
// keep their goals) and the walk goes on; the strict rule refuses the gait before walking it.
TEST_P(EvaluationOnEachEngine, OutOfReachPeriodsAreSkippedAndCountedOrTheStrictRuleRefusesTheGait) {
  Candidate c = preset("p2-base");
  std::get<HighLevelGait>(c.gait).step_length_mm = 300;
  c.ground = GroundHeightRule::fixed(-470);  // the stance ends reach past the legs
  const EvaluationResult walked =
      evaluateInSimulation(dyretModel(), c, *findProtocol("final"), onCarpet(), 1);
  EXPECT_EQ(walked.status, EvaluationStatus::kOk) << walked.reason;
  EXPECT_GT(walked.skipped_periods, 0);
  EXPECT_GT(walked.speed_m_per_min, 1.0);
  EvaluationEnvironment strict = onCarpet();
  strict.strict_reachability = true;
  const EvaluationResult refused =
      evaluateInSimulation(dyretModel(), c, *findProtocol("final"), strict, 1);
  EXPECT_EQ(refused.status, EvaluationStatus::kInvalid);
  EXPECT_NE(refused.reason.find("out of reach"), std::string::npos) << refused.reason;
  EXPECT_EQ(refused.sim_steps, 0);
  // A reachable gait skips nothing.
  EXPECT_EQ(evaluateInSimulation(dyretModel(), preset("p2-base"), *findProtocol("final"),
                                 onCarpet(), 1)
                .skipped_periods,
            0);
}

TEST_P(EvaluationOnEachEngine, NoiseSeedChangesStabilityButNotTheTrajectory) {
  const Candidate c = preset("p2-base");
  const auto protocol = *findProtocol("final");
  const EvaluationResult a = evaluateInSimulation(dyretModel(), c, protocol, onCarpet(), 1);
  const EvaluationResult b = evaluateInSimulation(dyretModel(), c, protocol, onCarpet(), 1);
  const EvaluationResult other = evaluateInSimulation(dyretModel(), c, protocol, onCarpet(), 2);
  EXPECT_EQ(a.speed_m_per_min, b.speed_m_per_min);
  EXPECT_EQ(a.stability, b.stability);
  EXPECT_EQ(a.energy_j, b.energy_j);
  EXPECT_EQ(a.distance_m, other.distance_m);
  EXPECT_EQ(a.energy_j, other.energy_j);
  EXPECT_NE(a.stability, other.stability);
}

// The evaluation noise (friction, contact, start pose, servo position) spreads repeated walks of
// one gait as the robot's spread, from the noise seed alone: the same seed gives the same bits on
// any thread, and it is off unless asked for.
TEST_P(EvaluationOnEachEngine, EvaluationNoiseSpreadsTheWalksBySeedAndRepeatsExactly) {
  const Candidate c = preset("p2-base");
  const auto protocol = *findProtocol("final");
  EvaluationEnvironment noisy = onCarpet();
  noisy.noise.enabled = true;
  std::vector<BatchItem> batch;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    batch.push_back({c, seed});
  }
  const auto one = evaluateBatch(dyretModel(), batch, protocol, noisy, 1);
  const auto two = evaluateBatch(dyretModel(), batch, protocol, noisy, 2);
  std::set<double> speeds;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(one[i].speed_m_per_min, two[i].speed_m_per_min);
    EXPECT_EQ(one[i].distance_m, two[i].distance_m);
    EXPECT_EQ(one[i].status, EvaluationStatus::kOk) << one[i].reason;
    speeds.insert(one[i].distance_m);
  }
  EXPECT_EQ(speeds.size(), batch.size());  // every seed walks its own walk
  const double spread = *speeds.rbegin() - *speeds.begin();
  EXPECT_GT(spread, 0.005);
  EXPECT_LT(spread, 0.3);  // a spread, not another gait
  // Off by default: the library's evaluation depends on the gait alone.
  EXPECT_FALSE(labCarpet().noise.enabled);
}

TEST_P(EvaluationOnEachEngine, SurfacesAndVoltageChangeTheOutcome) {
  const Candidate c = preset("p2-base");
  const auto protocol = *findProtocol("final");
  const EvaluationResult carpet = evaluateInSimulation(dyretModel(), c, protocol, onCarpet(), 1);
  EvaluationEnvironment ice = onCarpet();
  ice.surface = *findSurfacePreset("ice");
  const EvaluationResult on_ice = evaluateInSimulation(dyretModel(), c, protocol, ice, 1);
  EXPECT_NE(carpet.distance_m, on_ice.distance_m);
  EvaluationEnvironment gravel = onCarpet();
  gravel.surface = *findSurfacePreset("gravel");
  const EvaluationResult on_gravel = evaluateInSimulation(dyretModel(), c, protocol, gravel, 1);
  expectFinite(on_gravel);
  EvaluationEnvironment low = onCarpet();
  low.voltage_v = 10.0;
  const EvaluationResult low_voltage = evaluateInSimulation(dyretModel(), c, protocol, low, 1);
  EXPECT_NE(carpet.energy_j, low_voltage.energy_j);
}

INSTANTIATE_TEST_SUITE_P(Setups, EvaluationOnEachEngine,
                         ::testing::ValuesIn(test::builtPhysicsSetups()),
                         test::physicsSetupTestName);

}  // namespace
}  // namespace dyret
