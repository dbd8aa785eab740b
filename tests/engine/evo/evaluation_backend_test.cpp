// The simulation backend of an evolution: with the engine_disagreement objective or a
// max_engine_disagreement, every evaluation walks in both physics engines (transferability).
#include "engine/evo/evaluation_backend.h"

#include <gtest/gtest.h>

#include "engine/eval/cross_engine.h"
#include "engine/io/experiment_config.h"
#include "engine/model/urdf_loader.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

std::vector<EvaluationOutcome> evaluate(const std::string& config_text, int individuals) {
  const ExperimentConfig config = parseExperimentConfig(config_text, "e.yaml");
  const RobotModel model = loadRobotModel(config.robot.urdfPath());
  const auto backend = makeSimulationBackend(config, model);
  std::vector<EvaluationRequest> requests;
  for (int i = 0; i < individuals; ++i) {
    EvaluationRequest r;
    r.individual_id = i + 1;
    r.genes.assign(std::size_t(config.geneCount()), 0.3 + 0.1 * i);
    r.noise_seed = std::uint64_t(i + 1);
    requests.push_back(r);
  }
  std::vector<EvaluationOutcome> outcomes(requests.size());
  backend->evaluate(requests, [&](std::size_t i, const EvaluationOutcome& outcome) {
    outcomes[i] = outcome;
    return true;
  });
  return outcomes;
}

TEST(SimulationBackend, TheEngineDisagreementIsAnObjectiveFromTheOtherEnginesWalk) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto outcomes = evaluate(
      "format: dyret-experiment/1\nprotocol: p4\nobjectives: [speed, engine_disagreement]\n", 3);
  for (const EvaluationOutcome& o : outcomes) {
    ASSERT_EQ(o.objectives.size(), 2U);
    ASSERT_TRUE(o.measurements.count("engine_disagreement"));
    EXPECT_EQ(o.objectives[1], o.measurements.at("engine_disagreement"));
    EXPECT_GE(o.objectives[1], 0.0);
    EXPECT_LE(o.objectives[1], 1.0);
  }
  // Without it, one engine only and no such figure.
  for (const EvaluationOutcome& o : evaluate("format: dyret-experiment/1\nprotocol: p4\n", 1)) {
    EXPECT_FALSE(o.measurements.count("engine_disagreement"));
  }
}

TEST(SimulationBackend, BeyondTheMostDisagreementAGaitIsInvalid) {
  if (!physicsEngineBuilt(PhysicsEngine::kMujoco))
    GTEST_SKIP() << "no MuJoCo in this build";
  const auto loose =
      evaluate("format: dyret-experiment/1\nprotocol: p4\nmax_engine_disagreement: 0.999\n", 3);
  const auto strict =
      evaluate("format: dyret-experiment/1\nprotocol: p4\nmax_engine_disagreement: 0.0001\n", 3);
  for (std::size_t i = 0; i < loose.size(); ++i) {
    const double disagreement = loose[i].measurements.at("engine_disagreement");
    EXPECT_EQ(strict[i].measurements.at("engine_disagreement"), disagreement);
    if (disagreement > 0.0001) {
      EXPECT_EQ(strict[i].status, EvaluationStatus::kInvalid);
      EXPECT_NE(strict[i].reason.find("the physics engines disagree"), std::string::npos)
          << strict[i].reason;
    }
  }
}

}  // namespace
}  // namespace dyret
