#include "engine/evo/nsga2.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/evo/test_problems.h"

namespace dyret {
namespace {

/// Runs a test problem for some generations; `tell_reversed` tells each generation backwards.
Nsga2 runProblem(const TestProblem& problem, Nsga2Config config, int generations,
                 std::uint64_t seed, bool tell_reversed = false) {
  Nsga2 nsga(config, problem.geneCount(), problem.objectives(), seed);
  while (nsga.generation() < generations) {
    auto ids = nsga.untold();
    if (tell_reversed) {
      std::reverse(ids.begin(), ids.end());
    }
    for (auto id : ids) {
      const auto& pending = nsga.pending();
      const auto it = std::find_if(pending.begin(), pending.end(),
                                   [id](const Individual& i) { return i.id == id; });
      nsga.tell(id, problem.evaluate(it->genes));
    }
  }
  return nsga;
}

double populationHypervolume(const Nsga2& nsga, const std::vector<double>& reference) {
  std::vector<std::vector<double>> points;
  for (const auto& ind : nsga.population()) {
    points.push_back(toMaximised(ind.objectives, nsga.objectives()));
  }
  return hypervolume(points, toMaximised(reference, nsga.objectives()));
}

Nsga2Config sbxConfig(int population) {
  Nsga2Config config;
  config.population = population;
  config.variation.crossover = VariationConfig::Crossover::kSbx;
  config.variation.mutation = VariationConfig::Mutation::kPolynomial;
  return config;
}

TEST(Nsga2, SolvesZdt1) {
  const TestProblem zdt1(TestProblem::Kind::kZdt1);
  const Nsga2 nsga = runProblem(zdt1, sbxConfig(100), 250, 1);
  const double hv = populationHypervolume(nsga, {1.0, 1.0});
  EXPECT_GE(hv, 0.64);  // optimum about 0.666
  EXPECT_LE(hv, 0.6667);
}

TEST(Nsga2, MakesProgressOnZdt2Zdt3AndDtlz2) {
  for (auto kind :
       {TestProblem::Kind::kZdt2, TestProblem::Kind::kZdt3, TestProblem::Kind::kDtlz2}) {
    const TestProblem problem(kind);
    // A far reference, so that early populations count too.
    const std::vector<double> reference(problem.objectives().size(),
                                        kind == TestProblem::Kind::kDtlz2 ? 3.0 : 11.0);
    const double early = populationHypervolume(runProblem(problem, sbxConfig(40), 2, 3), reference);
    const double late = populationHypervolume(runProblem(problem, sbxConfig(40), 60, 3), reference);
    EXPECT_GT(late, early) << problem.name();
  }
}

TEST(Nsga2, SameSeedSameRunWhateverTheTellOrder) {
  const TestProblem zdt1(TestProblem::Kind::kZdt1, 10);
  const Nsga2 a = runProblem(zdt1, sbxConfig(20), 10, 5);
  const Nsga2 b = runProblem(zdt1, sbxConfig(20), 10, 5, true);
  const Nsga2 c = runProblem(zdt1, sbxConfig(20), 10, 6);
  EXPECT_EQ(a.population(), b.population());
  EXPECT_NE(a.population(), c.population());
}

TEST(Nsga2, ResumingFromASavedStateGivesTheSameRun) {
  const TestProblem zdt1(TestProblem::Kind::kZdt1, 10);
  const Nsga2 straight = runProblem(zdt1, sbxConfig(12), 6, 9);
  Nsga2 first(sbxConfig(12), zdt1.geneCount(), zdt1.objectives(), 9);
  // Stop in the middle of generation 3, then continue from the saved state.
  while (first.generation() < 3 || first.untold().size() > 5) {
    const auto id = first.untold().front();
    const auto& p = first.pending();
    first.tell(id, zdt1.evaluate(std::find_if(p.begin(), p.end(), [id](const Individual& i) {
                                   return i.id == id;
                                 })->genes));
  }
  Nsga2 resumed(first.state());
  while (resumed.generation() < 6) {
    const auto id = resumed.untold().front();
    const auto& p = resumed.pending();
    resumed.tell(id, zdt1.evaluate(std::find_if(p.begin(), p.end(), [id](const Individual& i) {
                                     return i.id == id;
                                   })->genes));
  }
  EXPECT_EQ(resumed.population(), straight.population());
}

TEST(Nsga2, ThesisOperatorsMirrorAndDecay) {
  Nsga2Config config;
  config.population = 8;
  config.variation.sigma = 1.0 / 6.0;
  config.variation.sigma_decay = 0.05;
  config.variation.sigma_min = 0.05;
  Nsga2 nsga(config, 10, {{"a", true}, {"b", true}}, 1);
  EXPECT_NEAR(nsga.sigmaFor(1), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(nsga.sigmaFor(2), 1.0 / 6.0 - 0.05, 1e-12);
  EXPECT_NEAR(nsga.sigmaFor(10), 0.05, 1e-12);
  for (int g = 0; g < 5; ++g) {
    for (auto id : nsga.untold()) {
      nsga.tell(id, {double(id % 7), double(id % 3)});
    }
    for (const auto& ind : nsga.pending()) {
      for (double gene : ind.genes) {
        ASSERT_GE(gene, 0.0);
        ASSERT_LE(gene, 1.0);
      }
      EXPECT_EQ(ind.parents.size(), 1U);  // no recombination
    }
  }
}

TEST(Nsga2, ConstraintIsRespectedByEveryOffspring) {
  Nsga2Config config;
  config.population = 10;
  const auto constraint = [](const std::vector<double>& g) { return g[0] + g[1] <= 1.0; };
  Nsga2 nsga(config, 3, {{"a", true}}, 2, constraint);
  for (int g = 0; g < 8; ++g) {
    for (const auto& ind : nsga.pending()) {
      ASSERT_TRUE(constraint(ind.genes));
    }
    for (auto id : nsga.untold()) {
      nsga.tell(id, {double(id)});
    }
  }
}

TEST(Nsga2, SingleObjectiveKeepsTheBest) {
  Nsga2Config config;
  config.population = 8;
  Nsga2 nsga(config, 2, {{"f", false}}, 4);
  double best_seen = 1e9;
  for (int g = 0; g < 15; ++g) {
    for (auto id : nsga.untold()) {
      const auto& p = nsga.pending();
      const auto& genes =
          std::find_if(p.begin(), p.end(), [id](const Individual& i) { return i.id == id; })->genes;
      const double f = (genes[0] - 0.3) * (genes[0] - 0.3) + (genes[1] - 0.7) * (genes[1] - 0.7);
      best_seen = std::min(best_seen, f);
      nsga.tell(id, {f});
    }
    double best_in_population = 1e9;
    for (const auto& ind : nsga.population()) {
      best_in_population = std::min(best_in_population, ind.objectives[0]);
    }
    EXPECT_DOUBLE_EQ(best_in_population, best_seen);  // elitism
  }
  EXPECT_LT(best_seen, 0.01);
}

}  // namespace
}  // namespace dyret
