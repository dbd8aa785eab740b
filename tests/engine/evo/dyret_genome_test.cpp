#include "engine/evo/dyret_genome.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/gait/complexity_map.h"
#include "engine/gait/gait_fields.h"

namespace dyret {
namespace {

TEST(DyretGenome, HighLevelRangesOfP3) {
  DyretGenome genome;
  EXPECT_EQ(genome.geneCount(), 10);
  const Candidate low = genome.decode(std::vector<double>(10, 0.0));
  const auto& l = std::get<HighLevelGait>(low.gait);
  EXPECT_DOUBLE_EQ(l.step_length_mm, 5.0);
  EXPECT_DOUBLE_EQ(l.step_height_mm, 25.0);
  EXPECT_DOUBLE_EQ(l.frequency_hz, 0.2);
  EXPECT_DOUBLE_EQ(l.wag_phase, -0.2);
  const Candidate high = genome.decode(std::vector<double>(10, 1.0));
  const auto& h = std::get<HighLevelGait>(high.gait);
  EXPECT_DOUBLE_EQ(h.step_length_mm, 300.0);
  EXPECT_DOUBLE_EQ(h.frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(h.lift_duration, 0.2);
  EXPECT_DOUBLE_EQ(high.morphology.leg(Leg::kFrontLeft).femur_mm, 25.0);
  EXPECT_DOUBLE_EQ(high.morphology.leg(Leg::kBackRight).tibia_mm, 95.0);
  EXPECT_FALSE(genome.withinSpeedCap(std::vector<double>(10, 1.0)));  // 36 m/min
  EXPECT_TRUE(genome.withinSpeedCap(std::vector<double>(10, 0.0)));
}

TEST(DyretGenome, MorphologyGenesCanBeFixedOrSplit) {
  DyretGenome fixed;
  fixed.morphology_genes = DyretGenome::MorphologyGenes::kNone;
  fixed.fixed_morphology = Morphology::uniform(10, 20, MorphologyLimits{});
  EXPECT_EQ(fixed.geneCount(), 8);
  EXPECT_EQ(fixed.decode(std::vector<double>(8, 0.5)).morphology, fixed.fixed_morphology);
  DyretGenome split;
  split.morphology_genes = DyretGenome::MorphologyGenes::kFrontRear;
  EXPECT_EQ(split.geneCount(), 12);
  std::vector<double> genes(12, 0.0);
  genes[8] = 1.0;   // front femur
  genes[11] = 1.0;  // rear tibia
  const Morphology m = split.decode(genes).morphology;
  EXPECT_DOUBLE_EQ(m.leg(Leg::kFrontRight).femur_mm, 25.0);
  EXPECT_DOUBLE_EQ(m.leg(Leg::kBackLeft).femur_mm, 0.0);
  EXPECT_DOUBLE_EQ(m.leg(Leg::kBackLeft).tibia_mm, 95.0);
  EXPECT_EQ(split.geneNames().size(), 12U);
}

// The gene plots show genes in their units: the decoded candidate's values, by name.
TEST(DyretGenome, GeneValuesAreTheDecodedParametersInTheirUnits) {
  DyretGenome split;
  split.morphology_genes = DyretGenome::MorphologyGenes::kFrontRear;
  std::vector<double> genes(12, 1.0);
  genes[11] = 0.0;  // rear tibia
  const auto values = split.geneValues(genes);
  ASSERT_EQ(values.size(), 12U);
  EXPECT_DOUBLE_EQ(*values[0], 300.0);  // step length, mm
  EXPECT_DOUBLE_EQ(*values[3], 2.0);    // frequency, Hz
  EXPECT_DOUBLE_EQ(*values[8], 25.0);   // front femur, mm
  EXPECT_DOUBLE_EQ(*values[11], 0.0);   // rear tibia, mm
  DyretGenome complexity;
  complexity.controller = DyretGenome::Controller::kVariableComplexity;
  const auto vc = complexity.geneValues(std::vector<double>(complexity.geneCount(), 0.5));
  EXPECT_TRUE(vc[1].has_value());    // frequency: one parameter
  EXPECT_FALSE(vc[5].has_value());   // a ground gene goes through the complexity map
  EXPECT_FALSE(vc[9].has_value());   // so does an air gene
  EXPECT_TRUE(vc[16].has_value());   // femur extension
}

TEST(DyretGenome, VariableComplexityStaysInsideTheWindows) {
  for (double c : {0.0, 0.2, 0.5, 1.0}) {
    DyretGenome genome;
    genome.controller = DyretGenome::Controller::kVariableComplexity;
    genome.complexity = c;
    EXPECT_EQ(genome.geneCount(), 18);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> genes(18);
      for (double& g : genes) {
        g = u(rng);
      }
      const Candidate candidate = genome.decode(genes);
      const auto& gait = std::get<VariableComplexityGait>(candidate.gait);
      const auto window = complexityWindow(complexity_ranges::kAir1Z, c);
      EXPECT_GE(gait.air1_mm.z(), window.lo - 1e-12);
      EXPECT_LE(gait.air1_mm.z(), window.hi + 1e-12);
      EXPECT_GE(gait.ground_front_y_mm,
                complexityWindow(complexity_ranges::kGroundFrontY, c).lo - 1e-12);
      // Every decoded value is inside what gait files accept.
      const auto& fields = gaitFields(candidate.gait);
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const double v = gaitFieldValue(candidate.gait, i);
        EXPECT_GE(v, fields[i].min - 1e-9) << fields[i].path();
        EXPECT_LE(v, fields[i].max + 1e-9) << fields[i].path();
      }
    }
  }
}

TEST(DyretGenome, PopulationByComplexity) {
  EXPECT_EQ(populationForComplexity(0.0), 8);
  EXPECT_EQ(populationForComplexity(0.2), 16);
  EXPECT_EQ(populationForComplexity(0.5), 32);
  EXPECT_EQ(populationForComplexity(1.0), 64);
}

}  // namespace
}  // namespace dyret
