#include "engine/store/run_comparison.h"

#include <map>

#include "engine/core/error.h"
#include "engine/gait/gait_fields.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

/// Named numbers of one individual for comparisons: its gait and morphology for DyRET runs,
/// its genes for test problems.
std::vector<std::pair<std::string, double>> parameters(const ExperimentConfig& config,
                                                       const std::vector<double>& genes) {
  std::vector<std::pair<std::string, double>> out;
  if (config.isTestProblem()) {
    for (std::size_t i = 0; i < genes.size(); ++i) {
      out.emplace_back("x" + std::to_string(i + 1), genes[i]);
    }
    return out;
  }
  const Candidate candidate = config.genome.decode(genes);
  const auto& fields = gaitFields(candidate.gait);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    out.emplace_back(fields[i].path(), gaitFieldValue(candidate.gait, i));
  }
  out.emplace_back("front_femur_extension_mm", candidate.morphology.leg(Leg::kFrontLeft).femur_mm);
  out.emplace_back("front_tibia_extension_mm", candidate.morphology.leg(Leg::kFrontLeft).tibia_mm);
  out.emplace_back("rear_femur_extension_mm", candidate.morphology.leg(Leg::kBackLeft).femur_mm);
  out.emplace_back("rear_tibia_extension_mm", candidate.morphology.leg(Leg::kBackLeft).tibia_mm);
  return out;
}

/// The final populations of a group of runs, as named values in a stable order.
struct Group {
  std::vector<std::string> runs;
  ExperimentConfig config;
  std::map<std::string, std::vector<double>> values;
  std::vector<std::string> order;
};

Group loadGroup(const std::vector<std::filesystem::path>& runs) {
  Group group;
  bool first = true;
  for (const auto& run : runs) {
    group.runs.push_back(run.string());
    const auto store = RunStore::open(run, RunAccess::kRead);
    const ExperimentConfig config = runConfig(*store);
    const RunReport report = buildRunReport(*store);
    if (report.generations.empty()) {
      throw ConfigError(run.string() + ": the run has no finished generation to compare");
    }
    if (first) {
      group.config = config;
      first = false;
    } else if (config.resolvedObjectives() != group.config.resolvedObjectives() ||
               config.problem != group.config.problem) {
      throw ConfigError(run.string() + ": a group's runs must share their problem and objectives");
    }
    const auto add = [&group](const std::string& key, double value) {
      if (!group.values.count(key)) {
        group.order.push_back(key);
      }
      group.values[key].push_back(value);
    };
    for (const auto& ind : report.generations.back().population) {
      for (std::size_t k = 0; k < report.objectives.size(); ++k) {
        add(report.objectives[k].name, ind.objectives[k]);
      }
      for (const auto& [name, value] : parameters(config, ind.genes)) {
        add(name, value);
      }
    }
  }
  return group;
}

}  // namespace

RunComparison compareRuns(const std::vector<std::filesystem::path>& a,
                          const std::vector<std::filesystem::path>& b) {
  const Group ga = loadGroup(a);
  const Group gb = loadGroup(b);
  if (ga.config.problem != gb.config.problem ||
      ga.config.resolvedObjectives() != gb.config.resolvedObjectives()) {
    throw ConfigError("compare: the groups' runs must share their problem and objectives");
  }
  RunComparison comparison{ga.runs, gb.runs, {}};
  std::vector<double> p;
  for (const auto& key : ga.order) {
    if (!gb.values.count(key)) {
      continue;
    }
    ComparedValue value;
    value.name = key;
    value.a = ga.values.at(key);
    value.b = gb.values.at(key);
    value.test = mannWhitneyU(value.a, value.b);
    value.cliffs_delta = cliffsDelta(value.a, value.b);
    p.push_back(value.test.p_value);
    comparison.values.push_back(std::move(value));
  }
  const auto adjusted = holmAdjust(p);
  for (std::size_t i = 0; i < comparison.values.size(); ++i) {
    comparison.values[i].p_holm = adjusted[i];
  }
  return comparison;
}

}  // namespace dyret
