#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/eval/evaluation.h"
#include "engine/evo/evaluation_backend.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/surface_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/stats/nonparametric.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret::cli {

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

struct Group {
  std::vector<std::string> runs;
  ExperimentConfig config;
  std::map<std::string, std::vector<double>> values;  // objective or parameter -> final population
  std::vector<std::string> order;
};

Group loadGroup(const std::string& list) {
  Group group;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    group.runs.push_back(
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  bool first = true;
  for (const auto& run : group.runs) {
    const auto store = RunStore::open(run, RunAccess::kRead);
    const ExperimentConfig config = runConfig(*store);
    const RunReport report = buildRunReport(*store);
    if (report.generations.empty()) {
      throw ConfigError(run + ": the run has no finished generation to compare");
    }
    if (first) {
      group.config = config;
      first = false;
    } else if (config.resolvedObjectives() != group.config.resolvedObjectives() ||
               config.problem != group.config.problem) {
      throw ConfigError(run + ": a group's runs must share their problem and objectives");
    }
    for (const auto& ind : report.generations.back().population) {
      const auto add = [&](const std::string& key, double value) {
        if (!group.values.count(key)) {
          group.order.push_back(key);
        }
        group.values[key].push_back(value);
      };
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

void registerStatisticsCommands(CLI::App& app) {
  // reevaluate
  struct ReevaluateOptions {
    std::string run;
    std::int64_t individual = 0;
    int times = 10;
    double voltage_v = 0;
    std::string surface;
    std::string protocol;
  };
  auto o = std::make_shared<ReevaluateOptions>();
  CLI::App* reevaluate = app.add_subcommand(
      "reevaluate",
      "Evaluate one individual of a run again, N times (new noise seeds), optionally at "
      "another voltage or surface; the samples are stored with the individual");
  reevaluate->add_option("run", o->run, "run file")->required();
  reevaluate->add_option("--individual", o->individual, "individual id")->required();
  reevaluate->add_option("--times", o->times, "how many evaluations (1..1000)");
  reevaluate->add_option("--voltage", o->voltage_v, "servo supply voltage (V, 10..16)");
  reevaluate->add_option("--surface", o->surface, "surface name or file")->check(nonEmpty());
  reevaluate->add_option("--protocol", o->protocol, "p1, p3, p4 or final")->check(nonEmpty());
  reevaluate->callback([o] {
    checkRange(o->times, 1, 1000, "--times", "");
    const auto store = RunStore::open(o->run, RunAccess::kAnnotate);
    const ExperimentConfig config = runConfig(*store);
    if (config.isTestProblem()) {
      throw ConfigError(o->run + ": re-evaluation is for DyRET runs (a " + config.problem +
                        " run is exact)");
    }
    const auto individual = requireIndividual(*store, o->run, o->individual);
    EvaluationEnvironment environment;
    environment.surface = o->surface.empty() ? config.surface : resolveSurface(o->surface);
    environment.voltage_v = o->voltage_v == 0 ? config.voltage_v : o->voltage_v;
    checkRange(environment.voltage_v, 10.0, 16.0, "--voltage", "V");
    environment.terrain_seed = config.seed;
    const std::string protocol_name = o->protocol.empty() ? config.protocol : o->protocol;
    const auto protocol = findProtocol(protocol_name);
    if (!protocol) {
      throw ConfigError("--protocol: '" + protocol_name + "' is not p1, p3, p4 or final");
    }
    const RobotModel model = loadRobotModel(bundledRobotUrdf());
    const Candidate candidate = config.genome.decode(individual.genes);
    const nlohmann::json env = {{"surface", environment.surface.name},
                                {"voltage_v", environment.voltage_v},
                                {"protocol", protocol_name}};
    const auto specs = config.resolvedObjectives();
    std::vector<std::vector<double>> samples(specs.size());
    for (int i = 0; i < o->times; ++i) {
      const EvaluationResult result = evaluateInSimulation(model, candidate, *protocol, environment,
                                                           1000003ULL * (i + 1) + o->individual);
      EvaluationOutcome outcome;
      outcome.status = result.status;
      outcome.reason = result.reason;
      outcome.objectives = dyretObjectives(result, config);
      outcome.wall_s = result.wall_s;
      outcome.measurements = {{"distance_m", result.distance_m}, {"energy_j", result.energy_j}};
      store->recordReevaluation(o->individual, outcome, env.dump(), "simulation");
      for (std::size_t k = 0; k < specs.size(); ++k) {
        samples[k].push_back(outcome.objectives[k]);
      }
    }
    std::printf("individual %lld, %d re-evaluations (%s, %s V, %s)\n",
                static_cast<long long>(o->individual), o->times, environment.surface.name.c_str(),
                formatNumber(environment.voltage_v).c_str(), protocol_name.c_str());
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const SampleSummary s = summarize(samples[k]);
      std::printf("  %-18s mean %s  sd %s  min %s  median %s  max %s\n", specs[k].name.c_str(),
                  formatFixed(s.mean, 4).c_str(), formatFixed(s.sd, 4).c_str(),
                  formatFixed(s.min, 4).c_str(), formatFixed(s.median, 4).c_str(),
                  formatFixed(s.max, 4).c_str());
    }
  });

  // compare
  struct CompareOptions {
    std::string a;
    std::string b;
    bool json = false;
  };
  auto c = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare the final populations of two runs (or two groups: a1.db,a2.db b1.db,b2.db): "
      "Mann-Whitney U with Holm correction and Cliff's delta for every objective and parameter");
  compare->add_option("a", c->a, "run file(s) of group A, comma-separated")->required();
  compare->add_option("b", c->b, "run file(s) of group B, comma-separated")->required();
  compare->add_flag("--json", c->json, "print JSON");
  compare->callback([c] {
    const Group a = loadGroup(c->a);
    const Group b = loadGroup(c->b);
    if (a.config.problem != b.config.problem ||
        a.config.resolvedObjectives() != b.config.resolvedObjectives()) {
      throw ConfigError("compare: the groups' runs must share their problem and objectives");
    }
    std::vector<std::string> keys;
    std::vector<MannWhitneyResult> tests;
    std::vector<double> deltas;
    for (const auto& key : a.order) {
      if (!b.values.count(key)) {
        continue;
      }
      keys.push_back(key);
      tests.push_back(mannWhitneyU(a.values.at(key), b.values.at(key)));
      deltas.push_back(cliffsDelta(a.values.at(key), b.values.at(key)));
    }
    std::vector<double> p;
    for (const auto& t : tests) {
      p.push_back(t.p_value);
    }
    const auto adjusted = holmAdjust(p);
    if (c->json) {
      nlohmann::ordered_json json;
      json["a"] = a.runs;
      json["b"] = b.runs;
      json["tests"] = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < keys.size(); ++i) {
        const SampleSummary sa = summarize(a.values.at(keys[i]));
        const SampleSummary sb = summarize(b.values.at(keys[i]));
        json["tests"].push_back({{"name", keys[i]},
                                 {"median_a", sa.median},
                                 {"median_b", sb.median},
                                 {"u", tests[i].u},
                                 {"p", tests[i].p_value},
                                 {"p_holm", adjusted[i]},
                                 {"exact", tests[i].exact},
                                 {"cliffs_delta", deltas[i]}});
      }
      std::cout << json.dump(2) << "\n";
      return;
    }
    std::printf("%-28s %10s %10s %8s %9s %9s %8s\n", "", "median A", "median B", "U", "p",
                "p (Holm)", "delta");
    for (std::size_t i = 0; i < keys.size(); ++i) {
      std::printf("%-28s %10s %10s %8s %9s %9s %8s%s\n", keys[i].c_str(),
                  formatFixed(summarize(a.values.at(keys[i])).median, 3).c_str(),
                  formatFixed(summarize(b.values.at(keys[i])).median, 3).c_str(),
                  formatFixed(tests[i].u, 1).c_str(), formatFixed(tests[i].p_value, 4).c_str(),
                  formatFixed(adjusted[i], 4).c_str(), formatFixed(deltas[i], 3).c_str(),
                  adjusted[i] < 0.05 ? "  *" : "");
    }
  });
}

}  // namespace dyret::cli
