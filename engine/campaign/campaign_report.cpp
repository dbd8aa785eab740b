#include "engine/campaign/campaign_report.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

/// One run file of the campaign, read.
struct LoadedRun {
  const PlannedRun* plan{nullptr};
  std::filesystem::path path;
  ExperimentConfig config;
  RunReport report;
};

std::string objectiveNames(const RunReport& report) {
  std::string out;
  for (const auto& o : report.objectives) {
    out += (out.empty() ? "" : ", ") + o.name;
  }
  return out;
}

/// The run's archive hypervolume after `evaluations` (its last generation at or before), or
/// nullopt when the run has not got so far.
std::optional<double> hypervolumeAt(const RunReport& report, std::int64_t evaluations) {
  if (report.generations.empty() || report.generations.back().evaluations < evaluations) {
    return std::nullopt;
  }
  std::optional<double> value;
  for (const auto& g : report.generations) {
    if (g.evaluations > evaluations) {
      break;
    }
    value = g.hypervolume;
  }
  return value.value_or(0.0);  // before the first generation: nothing dominated yet
}

HypervolumeBand bandOf(const std::vector<const LoadedRun*>& runs) {
  std::set<std::int64_t> counts;
  for (const LoadedRun* run : runs) {
    for (const auto& g : run->report.generations) {
      counts.insert(g.evaluations);
    }
  }
  HypervolumeBand band;
  for (std::int64_t count : counts) {
    std::vector<double> values;
    for (const LoadedRun* run : runs) {
      if (const auto hv = hypervolumeAt(run->report, count)) {
        values.push_back(*hv);
      }
    }
    if (values.empty()) {
      continue;
    }
    const Quartiles q = quartilesOf(values);
    band.evaluations.push_back(count);
    band.median.push_back(q.median);
    band.q25.push_back(q.q25);
    band.q75.push_back(q.q75);
    band.runs.push_back(q.n);
  }
  return band;
}

/// The leg length of a decoded candidate, as % of the range its morphology genes span.
std::optional<Quartiles> lengthUsed(const std::vector<const LoadedRun*>& runs) {
  std::vector<double> used;
  for (const LoadedRun* run : runs) {
    const ExperimentConfig& config = run->config;
    if (config.isTestProblem() || run->report.generations.empty()) {
      continue;
    }
    const DyretGenome& genome = config.genome;
    const int first = genome.gaitGeneCount();
    const int count = genome.geneCount() - first;
    if (count <= 0) {
      continue;
    }
    const auto total = [&genome](const std::vector<double>& genes) {
      const Morphology m = genome.decode(genes).morphology;
      double sum = 0.0;
      for (Leg leg : kAllLegs) {
        sum += m.leg(leg).femur_mm + m.leg(leg).tibia_mm;
      }
      return sum;
    };
    for (const auto& ind : run->report.generations.back().population) {
      std::vector<double> lo = ind.genes;
      std::vector<double> hi = ind.genes;
      std::fill(lo.begin() + first, lo.end(), 0.0);
      std::fill(hi.begin() + first, hi.end(), 1.0);
      const double range = total(hi) - total(lo);
      if (range > 1e-9) {
        used.push_back(100.0 * (total(ind.genes) - total(lo)) / range);
      }
    }
  }
  if (used.empty()) {
    return std::nullopt;
  }
  return quartilesOf(used);
}

/// Fisher's discriminant of the genes [first, last) of two groups' final populations.
DiscriminantResult discriminantOf(const std::vector<const LoadedRun*>& a,
                                  const std::vector<const LoadedRun*>& b,
                                  const std::vector<std::string>& names, std::size_t first,
                                  std::size_t last) {
  DiscriminantInput input;
  input.names.assign(names.begin() + first, names.begin() + last);
  const auto rows = [first, last](const std::vector<const LoadedRun*>& runs) {
    std::vector<std::vector<double>> out;
    for (const LoadedRun* run : runs) {
      if (run->report.generations.empty()) {
        continue;
      }
      for (const auto& ind : run->report.generations.back().population) {
        if (ind.genes.size() >= last) {
          out.emplace_back(ind.genes.begin() + first, ind.genes.begin() + last);
        }
      }
    }
    return out;
  };
  input.a = rows(a);
  input.b = rows(b);
  return fisherDiscriminant(input);
}

GroupComparison compareGroups(const std::string& a, const std::string& b,
                              const std::map<std::string, std::vector<const LoadedRun*>>& members) {
  const auto paths = [&members](const std::string& group) {
    std::vector<std::filesystem::path> out;
    for (const LoadedRun* run : members.at(group)) {
      if (!run->report.generations.empty()) {
        out.push_back(run->path);
      }
    }
    if (out.empty()) {
      throw ConfigError("compare: the group " + group + " has no run with a finished generation");
    }
    return out;
  };
  GroupComparison comparison{a, b, compareRuns(paths(a), paths(b)), {}};
  // The discriminants are of the genes themselves (in [0, 1]), as P3 analysed them.
  const LoadedRun& any = *members.at(a).front();
  std::vector<std::string> names = any.report.gene_names;
  if (any.config.isTestProblem()) {
    // A test problem's genes are x1 ... xn; groups of other sizes share the first ones.
    std::size_t shared = std::numeric_limits<std::size_t>::max();
    for (const auto& group : {a, b}) {
      for (const LoadedRun* run : members.at(group)) {
        shared = std::min<std::size_t>(shared, run->config.geneCount());
      }
    }
    names.clear();
    for (std::size_t i = 0; i < shared; ++i) {
      names.push_back("x" + std::to_string(i + 1));
    }
  }
  const std::size_t genes = names.size();
  if (any.config.isTestProblem()) {
    comparison.discriminants.emplace_back(
        "all", discriminantOf(members.at(a), members.at(b), names, 0, genes));
  } else {
    const std::size_t control = std::min<std::size_t>(any.config.genome.gaitGeneCount(), genes);
    comparison.discriminants.emplace_back(
        "morphology", discriminantOf(members.at(a), members.at(b), names, control, genes));
    comparison.discriminants.emplace_back(
        "control", discriminantOf(members.at(a), members.at(b), names, 0, control));
  }
  return comparison;
}

}  // namespace

Quartiles quartilesOf(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const auto at = [&values](double q) {
    const double position = q * double(values.size() - 1);
    const std::size_t below = static_cast<std::size_t>(position);
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - double(below)) * (values[above] - values[below]);
  };
  return {at(0.25), at(0.5), at(0.75), static_cast<int>(values.size())};
}

CampaignReport buildCampaignReport(const CampaignFolder& folder) {
  CampaignReport report;
  report.name = folder.plan.spec.name;
  report.dir = folder.dir.string();

  std::vector<LoadedRun> loaded;
  loaded.reserve(folder.plan.runs.size());
  for (const auto& run : folder.plan.runs) {
    const auto path = folder.runPath(run);
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      continue;
    }
    const auto store = RunStore::open(path, RunAccess::kRead);
    loaded.push_back({&run, path, runConfig(*store), buildRunReport(*store)});
  }

  std::map<std::string, std::vector<const LoadedRun*>> members;
  for (const auto& run : loaded) {
    members[run.plan->group].push_back(&run);
  }
  std::set<std::string> objective_sets;
  for (const auto& name : folder.plan.groups) {
    CampaignGroup group;
    group.name = name;
    for (const auto& run : folder.plan.runs) {
      group.runs_planned += run.group == name ? 1 : 0;
    }
    const auto it = members.find(name);
    if (it != members.end()) {
      std::vector<double> finals;
      for (const LoadedRun* run : it->second) {
        group.runs.push_back(run->plan->name);
        group.runs_finished += run->report.finished ? 1 : 0;
        if (run->report.finished) {
          finals.push_back(run->report.final_hypervolume);
        }
      }
      group.objectives = objectiveNames(it->second.front()->report);
      objective_sets.insert(group.objectives);
      group.hypervolume = bandOf(it->second);
      if (!finals.empty()) {
        group.final_hypervolume = quartilesOf(finals);
      }
      group.length_used_percent = lengthUsed(it->second);
    }
    report.groups.push_back(std::move(group));
  }
  if (loaded.empty()) {
    report.notes.push_back("no run has started yet");
    return report;
  }

  // The best group per budget, when the groups' hypervolumes measure the same objectives.
  std::vector<std::int64_t> budgets(folder.plan.spec.budgets.begin(),
                                    folder.plan.spec.budgets.end());
  if (budgets.empty()) {
    std::int64_t most = 0;
    for (const auto& run : loaded) {
      if (!run.report.generations.empty()) {
        most = std::max(most, run.report.generations.back().evaluations);
      }
    }
    budgets.push_back(most);
  }
  if (objective_sets.size() > 1) {
    report.notes.push_back(
        "the groups evolve different objectives, so their hypervolumes are not ranked against "
        "each other");
  } else if (report.groups.size() > 1) {
    for (std::int64_t budget : budgets) {
      BudgetRanking ranking;
      ranking.budget = budget;
      std::map<std::string, std::vector<double>> at_budget;
      for (const auto& [name, runs] : members) {
        for (const LoadedRun* run : runs) {
          if (const auto hv = hypervolumeAt(run->report, budget)) {
            at_budget[name].push_back(*hv);
          }
        }
      }
      for (const auto& name : folder.plan.groups) {
        if (at_budget.count(name)) {
          ranking.groups.emplace_back(name, quartilesOf(at_budget[name]));
        }
      }
      if (ranking.groups.empty()) {
        report.notes.push_back("no run has reached " + std::to_string(budget) + " evaluations");
        continue;
      }
      std::stable_sort(
          ranking.groups.begin(), ranking.groups.end(),
          [](const auto& x, const auto& y) { return x.second.median > y.second.median; });
      if (ranking.groups.size() > 1) {
        const auto& best = at_budget[ranking.groups[0].first];
        const auto& next = at_budget[ranking.groups[1].first];
        ranking.best_vs_next = mannWhitneyU(best, next);
        ranking.cliffs_delta = cliffsDelta(best, next);
      }
      report.budgets.push_back(std::move(ranking));
    }
  }

  // Final populations compared: the pairs the campaign names, else its two groups.
  std::vector<std::pair<std::string, std::string>> pairs = folder.plan.spec.compare;
  if (pairs.empty() && folder.plan.groups.size() == 2) {
    pairs.emplace_back(folder.plan.groups[0], folder.plan.groups[1]);
  } else if (pairs.empty() && folder.plan.groups.size() > 2) {
    report.notes.push_back("name pairs of groups under compare: to compare final populations");
  }
  for (const auto& [a, b] : pairs) {
    if (!members.count(a) || !members.count(b)) {
      report.notes.push_back("compare " + a + " with " + b + ": a group has no run yet");
      continue;
    }
    try {
      report.comparisons.push_back(compareGroups(a, b, members));
    } catch (const ConfigError& e) {
      report.notes.push_back(std::string("compare ") + a + " with " + b + ": " + e.what());
    }
  }
  if (folder.plan.spec.reevaluation) {
    report.reevaluations = readReevaluations(folder);
    if (report.reevaluations.empty()) {
      report.notes.push_back("the re-evaluation waits for the runs to finish");
    }
    for (const auto& r : report.reevaluations) {
      if (r.walks_missing > 0) {
        report.notes.push_back("the re-evaluation of " + r.group + " misses " +
                               std::to_string(r.walks_missing) + " walks (run the campaign again)");
      }
    }
  }
  return report;
}

}  // namespace dyret
