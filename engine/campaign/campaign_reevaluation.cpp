#include "engine/campaign/campaign_reevaluation.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include "engine/evo/objectives_space.h"
#include "engine/io/surface_file.h"
#include "engine/store/reevaluation.h"
#include "engine/store/run_report_builder.h"

namespace dyret {

namespace {

ReevaluationRequest requestFor(const ReevaluationCondition& condition, std::int64_t individual) {
  ReevaluationRequest request;
  request.individual = individual;
  request.voltage_v = condition.voltage_v;
  if (!condition.surface.empty()) {
    request.surface = resolveSurface(condition.surface, "reevaluate.conditions.surface");
  }
  request.protocol = condition.protocol;
  return request;
}

/// The samples already recorded for an individual in one condition (its environment's JSON).
std::vector<std::vector<double>> recordedSamples(const RunStore& store, std::int64_t individual,
                                                 const std::string& environment_json) {
  std::vector<std::vector<double>> out;
  for (const StoredEvaluation& e : store.evaluations()) {
    if (e.kind == EvaluationKind::kReevaluation && e.individual_id == individual &&
        e.environment == environment_json) {
      out.push_back(e.objectives);
    }
  }
  return out;
}

/// The environment a condition's walks record.
std::string environmentOfCondition(const RunStore& store, const ReevaluationCondition& condition,
                                   std::int64_t individual) {
  return reevaluationEnvironment(store, requestFor(condition, individual));
}

bool allFinished(const CampaignFolder& folder, const std::vector<std::string>& groups) {
  for (const auto& run : folder.plan.runs) {
    if (std::find(groups.begin(), groups.end(), run.group) == groups.end()) {
      continue;
    }
    std::error_code error;
    if (!std::filesystem::exists(folder.runPath(run), error) ||
        !buildRunReport(*RunStore::open(folder.runPath(run), RunAccess::kRead)).finished) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::string> reevaluatedGroups(const CampaignFolder& folder) {
  const auto& spec = folder.plan.spec.reevaluation;
  if (!spec) {
    return {};
  }
  return spec->groups.empty() ? folder.plan.groups : spec->groups;
}

std::vector<ChosenIndividual> chosenIndividuals(const CampaignFolder& folder,
                                                const std::string& group, int count) {
  std::vector<ChosenIndividual> members;
  std::vector<ObjectiveSpec> specs;
  for (std::size_t r = 0; r < folder.plan.runs.size(); ++r) {
    if (folder.plan.runs[r].group != group) {
      continue;
    }
    const RunReport report =
        buildRunReport(*RunStore::open(folder.runPath(folder.plan.runs[r]), RunAccess::kRead));
    specs = report.objectives;
    if (report.generations.empty()) {
      continue;
    }
    for (const auto& ind : report.generations.back().population) {
      members.push_back({r, ind.id, ind.objectives});
    }
  }
  std::vector<std::vector<double>> points;
  for (const auto& m : members) {
    points.push_back(toMaximised(m.objectives, specs));
  }
  std::vector<ChosenIndividual> front;
  if (!points.empty()) {
    const auto fronts = nonDominatedFronts(points);
    for (int i : fronts.front()) {
      front.push_back(members[static_cast<std::size_t>(i)]);
    }
  }
  // Best first by the first objective; ties by run and id, so the choice is always the same.
  std::sort(front.begin(), front.end(),
            [&specs](const ChosenIndividual& x, const ChosenIndividual& y) {
              const double a = specs[0].maximise ? x.objectives[0] : -x.objectives[0];
              const double b = specs[0].maximise ? y.objectives[0] : -y.objectives[0];
              return a != b ? a > b : (x.run != y.run ? x.run < y.run : x.id < y.id);
            });
  if (static_cast<int>(front.size()) <= count) {
    return front;
  }
  std::vector<ChosenIndividual> spread;
  for (int k = 0; k < count; ++k) {
    const std::size_t at =
        count == 1 ? 0
                   : static_cast<std::size_t>(
                         std::lround(double(k) * double(front.size() - 1) / double(count - 1)));
    spread.push_back(front[at]);
  }
  return spread;
}

bool runReevaluations(
    const CampaignFolder& folder, int jobs, const std::atomic<bool>* stop,
    const std::function<void(const std::string&, std::int64_t, const std::string&)>& on_walk) {
  const auto& spec = folder.plan.spec.reevaluation;
  if (!spec) {
    return true;
  }
  const std::vector<std::string> groups = reevaluatedGroups(folder);
  if (!allFinished(folder, groups)) {
    return false;
  }
  // The work of one run at a time (one writer per run file): its chosen individuals.
  std::map<std::size_t, std::vector<std::int64_t>> work;
  for (const auto& group : groups) {
    for (const auto& chosen : chosenIndividuals(folder, group, spec->individuals)) {
      work[chosen.run].push_back(chosen.id);
    }
  }
  std::vector<std::pair<std::size_t, std::vector<std::int64_t>>> tasks(work.begin(), work.end());
  std::mutex mutex;
  std::size_t next = 0;
  bool stopped = false;
  std::exception_ptr failure;
  const auto stopping = [stop] { return stop && stop->load(); };
  const auto worker = [&] {
    while (true) {
      std::size_t index = 0;
      {
        std::lock_guard lock(mutex);
        if (next >= tasks.size() || failure) {
          return;
        }
        index = next++;
      }
      try {
        const PlannedRun& run = folder.plan.runs[tasks[index].first];
        const auto store = RunStore::open(folder.runPath(run), RunAccess::kAnnotate);
        for (std::int64_t id : tasks[index].second) {
          for (const auto& condition : spec->conditions) {
            const std::string environment = environmentOfCondition(*store, condition, id);
            const int done = static_cast<int>(recordedSamples(*store, id, environment).size());
            for (int walk = done; walk < spec->times; ++walk) {
              if (stopping()) {
                std::lock_guard lock(mutex);
                stopped = true;
                return;
              }
              ReevaluationRequest request = requestFor(condition, id);
              request.first = walk;
              request.times = 1;
              reevaluate(*store, request);
              std::lock_guard lock(mutex);
              if (on_walk) {
                on_walk(run.name, id, condition.name);
              }
            }
          }
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        failure = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < std::min<int>(jobs, static_cast<int>(tasks.size())); ++i) {
    threads.emplace_back(worker);
  }
  worker();
  for (auto& thread : threads) {
    thread.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  return !stopped;
}

std::vector<GroupReevaluation> readReevaluations(const CampaignFolder& folder) {
  const auto& spec = folder.plan.spec.reevaluation;
  std::vector<GroupReevaluation> out;
  if (!spec || !allFinished(folder, reevaluatedGroups(folder))) {
    return out;
  }
  for (const auto& group : reevaluatedGroups(folder)) {
    GroupReevaluation result;
    result.group = group;
    for (const auto& condition : spec->conditions) {
      result.conditions.push_back(condition.name);
    }
    for (const auto& chosen : chosenIndividuals(folder, group, spec->individuals)) {
      const PlannedRun& run = folder.plan.runs[chosen.run];
      const auto store = RunStore::open(folder.runPath(run), RunAccess::kRead);
      if (result.objectives.empty()) {
        for (const auto& o : buildRunReport(*store).objectives) {
          result.objectives.push_back(o.name);
        }
      }
      ReevaluatedIndividual individual{run.name, chosen.id, chosen.objectives, {}};
      for (const auto& condition : spec->conditions) {
        const auto walks = recordedSamples(*store, chosen.id,
                                           environmentOfCondition(*store, condition, chosen.id));
        result.walks_missing += std::max(0, spec->times - static_cast<int>(walks.size()));
        std::vector<std::vector<double>> per_objective(result.objectives.size());
        for (const auto& walk : walks) {
          for (std::size_t k = 0; k < per_objective.size() && k < walk.size(); ++k) {
            per_objective[k].push_back(walk[k]);
          }
        }
        individual.samples.push_back(std::move(per_objective));
      }
      // Every pair of conditions, for each objective.
      for (std::size_t a = 0; a < spec->conditions.size(); ++a) {
        for (std::size_t b = a + 1; b < spec->conditions.size(); ++b) {
          for (std::size_t k = 0; k < result.objectives.size(); ++k) {
            const auto& x = individual.samples[a][k];
            const auto& y = individual.samples[b][k];
            if (x.empty() || y.empty()) {
              continue;
            }
            result.comparisons.push_back({run.name, chosen.id, result.objectives[k],
                                          spec->conditions[a].name, spec->conditions[b].name,
                                          mannWhitneyU(x, y), 1.0, cliffsDelta(x, y)});
          }
        }
      }
      result.individuals.push_back(std::move(individual));
    }
    std::vector<double> p;
    for (const auto& c : result.comparisons) {
      p.push_back(c.test.p_value);
    }
    const auto adjusted = holmAdjust(p);
    for (std::size_t i = 0; i < adjusted.size(); ++i) {
      result.comparisons[i].p_holm = adjusted[i];
    }
    out.push_back(std::move(result));
  }
  return out;
}

}  // namespace dyret
