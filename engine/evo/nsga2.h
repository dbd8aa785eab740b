#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/evo/objectives_space.h"
#include "engine/evo/random.h"

namespace dyret {

/// How offspring are made.
struct VariationConfig {
  enum class Crossover { kNone, kSbx };
  enum class Mutation { kGaussian, kPolynomial };
  Crossover crossover{Crossover::kNone};
  double crossover_probability{0.9};
  double sbx_eta{15.0};
  Mutation mutation{Mutation::kGaussian};
  /// Gaussian: standard deviation on every gene (probability 1), decaying per generation down to
  /// a floor, genes mirrored at the bounds (the thesis' operator).
  double sigma{1.0 / 6.0};
  double sigma_decay{0.0};
  double sigma_min{0.05};
  /// Polynomial: distribution index and per-gene probability (<= 0: 1 / genes).
  double polynomial_eta{20.0};
  double mutation_probability{-1.0};
  bool operator==(const VariationConfig&) const = default;
};

struct Nsga2Config {
  int population{8};
  VariationConfig variation;
  bool operator==(const Nsga2Config&) const = default;
};

/// One candidate solution: genes in [0, 1] and, once evaluated, its objective values.
struct Individual {
  std::int64_t id{0};
  int generation{0};
  std::vector<double> genes;
  std::vector<std::int64_t> parents;
  std::vector<double> objectives;  ///< as the specs say (not turned)
  bool evaluated{false};
  int rank{0};
  double crowding{0.0};
  bool operator==(const Individual&) const = default;
};

/// Everything an Nsga2 is, for saving a run after every evaluation and resuming it exactly.
struct Nsga2State {
  Nsga2Config config;
  int gene_count{0};
  std::vector<ObjectiveSpec> objectives;
  int generation{0};  ///< generation being evaluated (0: the initial random population)
  std::int64_t next_id{1};
  std::string random_state;
  std::vector<Individual> population;  ///< parents after the last selection
  std::vector<Individual> pending;     ///< the generation being evaluated (some may be told)
};

/// A genome the problem can use (e.g. the high-level gait's 10 m/min speed cap); offspring that
/// break it are mutated again.
using GenomeConstraint = std::function<bool(const std::vector<double>&)>;

/// NSGA-II (Deb et al. 2002) as ask/tell: fast non-dominated sorting, crowding distance, binary
/// tournament, elitist survivor selection. A generation is pending until every member is told;
/// told individuals may arrive in any order (selection uses creation order), so the run is the
/// same whoever evaluates, in whatever order. One objective is the same algorithm.
class Nsga2 {
 public:
  Nsga2(const Nsga2Config& config, int gene_count, std::vector<ObjectiveSpec> objectives,
        std::uint64_t seed, GenomeConstraint constraint = {});
  explicit Nsga2(Nsga2State state, GenomeConstraint constraint = {});

  /// The generation being evaluated: untold members still need an evaluation.
  const std::vector<Individual>& pending() const { return state_.pending; }
  std::vector<std::int64_t> untold() const;
  /// Reports objective values of a pending individual. The last one of a generation runs
  /// survivor selection and makes the next generation pending.
  void tell(std::int64_t id, const std::vector<double>& objectives);
  /// Replaces a pending, untold individual by a new one drawn the same way; returns its id.
  std::int64_t redraw(std::int64_t id);

  /// Parents after the last selection, with rank and crowding distance.
  const std::vector<Individual>& population() const { return state_.population; }
  int generation() const { return state_.generation; }
  const std::vector<ObjectiveSpec>& objectives() const { return state_.objectives; }
  int geneCount() const { return state_.gene_count; }
  const Nsga2State& state() const { return state_; }
  /// Mutation sigma used for a generation (with decay).
  double sigmaFor(int generation) const;

 private:
  Individual randomIndividual();
  void makeOffspring();
  void selectSurvivors();
  std::size_t tournament();
  void mutate(std::vector<double>& genes, int generation);
  void sbx(std::vector<double>& a, std::vector<double>& b);
  bool feasible(const std::vector<double>& genes) const {
    return !constraint_ || constraint_(genes);
  }

  Nsga2State state_;
  EvolutionRandom random_;
  GenomeConstraint constraint_;
};

/// Ranks and crowding distances of a set of individuals (by their objectives and specs).
void assignRankAndCrowding(std::vector<Individual>& individuals,
                           const std::vector<ObjectiveSpec>& specs);

}  // namespace dyret
