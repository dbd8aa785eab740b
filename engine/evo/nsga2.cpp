#include "engine/evo/nsga2.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/demand.h"

namespace dyret {

namespace {

/// g > 1 becomes 2 - g, g < 0 becomes -g, until inside (the thesis' mirroring).
double mirror(double gene) {
  for (int i = 0; i < 8 && (gene < 0.0 || gene > 1.0); ++i) {
    gene = gene > 1.0 ? 2.0 - gene : -gene;
  }
  return std::clamp(gene, 0.0, 1.0);
}

constexpr int kMaxRedraws = 100;

}  // namespace

void assignRankAndCrowding(std::vector<Individual>& individuals,
                           const std::vector<ObjectiveSpec>& specs) {
  std::vector<std::vector<double>> points;
  for (const Individual& ind : individuals) {
    points.push_back(toMaximised(ind.objectives, specs));
  }
  const auto fronts = nonDominatedFronts(points);
  for (std::size_t f = 0; f < fronts.size(); ++f) {
    const auto distances = crowdingDistances(points, fronts[f]);
    for (std::size_t i = 0; i < fronts[f].size(); ++i) {
      individuals[fronts[f][i]].rank = static_cast<int>(f);
      individuals[fronts[f][i]].crowding = distances[i];
    }
  }
}

Nsga2::Nsga2(const Nsga2Config& config, int gene_count, std::vector<ObjectiveSpec> objectives,
             std::uint64_t seed, GenomeConstraint constraint)
    : random_(seed), constraint_(std::move(constraint)) {
  DYRET_DEMAND(config.population >= 2 && gene_count >= 1 && !objectives.empty());
  state_.config = config;
  state_.gene_count = gene_count;
  state_.objectives = std::move(objectives);
  for (int i = 0; i < config.population; ++i) {
    state_.pending.push_back(randomIndividual());
  }
  state_.random_state = random_.saveState();
}

Nsga2::Nsga2(Nsga2State state, GenomeConstraint constraint)
    : state_(std::move(state)), constraint_(std::move(constraint)) {
  DYRET_DEMAND(random_.restoreState(state_.random_state));
}

Individual Nsga2::randomIndividual() {
  Individual ind;
  ind.id = state_.next_id++;
  ind.generation = state_.generation;
  ind.genes.resize(state_.gene_count);
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    for (double& gene : ind.genes) {
      gene = random_.uniform();
    }
    if (feasible(ind.genes)) {
      break;
    }
  }
  return ind;
}

std::vector<std::int64_t> Nsga2::untold() const {
  std::vector<std::int64_t> ids;
  for (const Individual& ind : state_.pending) {
    if (!ind.evaluated) {
      ids.push_back(ind.id);
    }
  }
  return ids;
}

void Nsga2::tell(std::int64_t id, const std::vector<double>& objectives) {
  DYRET_DEMAND(objectives.size() == state_.objectives.size());
  auto it = std::find_if(state_.pending.begin(), state_.pending.end(),
                         [id](const Individual& ind) { return ind.id == id; });
  DYRET_DEMAND(it != state_.pending.end() && !it->evaluated);
  it->objectives = objectives;
  it->evaluated = true;
  if (std::all_of(state_.pending.begin(), state_.pending.end(),
                  [](const Individual& i) { return i.evaluated; })) {
    selectSurvivors();
    ++state_.generation;
    makeOffspring();
    // Only a new generation draws numbers; writing the generator's state out after every
    // evaluation was a tenth of rank 0's cost.
    state_.random_state = random_.saveState();
  }
}

std::int64_t Nsga2::redraw(std::int64_t id) {
  auto it = std::find_if(state_.pending.begin(), state_.pending.end(),
                         [id](const Individual& ind) { return ind.id == id; });
  DYRET_DEMAND(it != state_.pending.end() && !it->evaluated);
  Individual fresh;
  if (state_.population.empty()) {
    fresh = randomIndividual();
  } else {
    fresh.id = state_.next_id++;
    fresh.generation = state_.generation;
    const Individual& parent = state_.population[tournament()];
    fresh.parents = {parent.id};
    for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
      fresh.genes = parent.genes;
      mutate(fresh.genes, state_.generation);
      if (feasible(fresh.genes)) {
        break;
      }
      fresh.genes = parent.genes;
    }
  }
  *it = fresh;
  state_.random_state = random_.saveState();
  return fresh.id;
}

void Nsga2::selectSurvivors() {
  std::vector<Individual> combined = state_.population;
  combined.insert(combined.end(), state_.pending.begin(), state_.pending.end());
  state_.pending.clear();
  assignRankAndCrowding(combined, state_.objectives);
  // Best rank first, then the least crowded; ties keep creation order.
  std::vector<std::size_t> order(combined.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (combined[a].rank != combined[b].rank) {
      return combined[a].rank < combined[b].rank;
    }
    return combined[a].crowding > combined[b].crowding;
  });
  std::vector<Individual> survivors;
  for (std::size_t i = 0;
       i < order.size() && survivors.size() < static_cast<std::size_t>(state_.config.population);
       ++i) {
    survivors.push_back(combined[order[i]]);
  }
  // Rank and crowding within the new population (what tournaments compare).
  assignRankAndCrowding(survivors, state_.objectives);
  state_.population = std::move(survivors);
}

std::size_t Nsga2::tournament() {
  const std::size_t a = random_.below(state_.population.size());
  const std::size_t b = random_.below(state_.population.size());
  const Individual& x = state_.population[a];
  const Individual& y = state_.population[b];
  if (x.rank != y.rank) {
    return x.rank < y.rank ? a : b;
  }
  return y.crowding > x.crowding ? b : a;
}

double Nsga2::sigmaFor(int generation) const {
  const VariationConfig& v = state_.config.variation;
  return std::max(v.sigma - v.sigma_decay * std::max(generation - 1, 0), v.sigma_min);
}

void Nsga2::mutate(std::vector<double>& genes, int generation) {
  const VariationConfig& v = state_.config.variation;
  if (v.mutation == VariationConfig::Mutation::kGaussian) {
    const double sigma = sigmaFor(generation);
    for (double& gene : genes) {
      gene = mirror(gene + sigma * random_.normal());
    }
    return;
  }
  // Polynomial mutation (Deb and Goyal), bounds [0, 1].
  const double probability =
      v.mutation_probability > 0.0 ? v.mutation_probability : 1.0 / genes.size();
  const double eta = v.polynomial_eta;
  for (double& gene : genes) {
    if (random_.uniform() >= probability) {
      continue;
    }
    const double u = random_.uniform();
    const double d1 = gene;
    const double d2 = 1.0 - gene;
    const double power = 1.0 / (eta + 1.0);
    double delta = 0.0;
    if (u < 0.5) {
      const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0);
      delta = std::pow(value, power) - 1.0;
    } else {
      const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0);
      delta = 1.0 - std::pow(value, power);
    }
    gene = std::clamp(gene + delta, 0.0, 1.0);
  }
}

void Nsga2::sbx(std::vector<double>& a, std::vector<double>& b) {
  // Simulated binary crossover (Deb and Agrawal) with bounds [0, 1], per gene with probability 0.5.
  const double eta = state_.config.variation.sbx_eta;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (random_.uniform() > 0.5 || std::abs(a[i] - b[i]) < 1e-14) {
      continue;
    }
    const double y1 = std::min(a[i], b[i]);
    const double y2 = std::max(a[i], b[i]);
    const double u = random_.uniform();
    const auto child = [&](double bound_distance) {
      const double beta = 1.0 + 2.0 * bound_distance / (y2 - y1);
      const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
      const double betaq = u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                                            : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
      return betaq;
    };
    const double c1 = std::clamp(0.5 * ((y1 + y2) - child(y1) * (y2 - y1)), 0.0, 1.0);
    const double c2 = std::clamp(0.5 * ((y1 + y2) + child(1.0 - y2) * (y2 - y1)), 0.0, 1.0);
    const bool swap = random_.uniform() < 0.5;
    a[i] = swap ? c2 : c1;
    b[i] = swap ? c1 : c2;
  }
}

void Nsga2::makeOffspring() {
  const VariationConfig& v = state_.config.variation;
  const int n = state_.config.population;
  while (static_cast<int>(state_.pending.size()) < n) {
    const Individual& p1 = state_.population[tournament()];
    const Individual& p2 = state_.population[tournament()];
    std::vector<double> c1 = p1.genes;
    std::vector<double> c2 = p2.genes;
    const bool crossed = v.crossover == VariationConfig::Crossover::kSbx &&
                         random_.uniform() < v.crossover_probability;
    if (crossed) {
      sbx(c1, c2);
    }
    const auto finish = [&](std::vector<double> genes, const Individual& parent,
                            std::vector<std::int64_t> parents) {
      // A mutation that breaks the problem's constraint is drawn again (the thesis' speed cap).
      std::vector<double> mutated = genes;
      for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
        mutated = genes;
        mutate(mutated, state_.generation);
        if (feasible(mutated)) {
          break;
        }
        mutated = parent.genes;
      }
      Individual child;
      child.id = state_.next_id++;
      child.generation = state_.generation;
      child.genes = std::move(mutated);
      child.parents = std::move(parents);
      state_.pending.push_back(std::move(child));
    };
    if (crossed) {
      finish(c1, p1, {p1.id, p2.id});
      if (static_cast<int>(state_.pending.size()) < n) {
        finish(c2, p2, {p1.id, p2.id});
      }
    } else {
      finish(c1, p1, {p1.id});
    }
  }
}

}  // namespace dyret
