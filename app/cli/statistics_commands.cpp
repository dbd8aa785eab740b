#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/cli_support.h"
#include "app/cli/comparison_output.h"
#include "app/cli/commands.h"
#include "engine/eval/environment_fields.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/eval/evaluation.h"
#include "engine/evo/evaluation_backend.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/calibration_file.h"
#include "engine/io/surface_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/stats/nonparametric.h"
#include "engine/store/engine_transfer.h"
#include "engine/store/reevaluation.h"
#include "engine/store/run_comparison.h"

namespace dyret::cli {

namespace {

/// "a.db,b.db" as run files.
std::vector<std::filesystem::path> runList(const std::string& list) {
  std::vector<std::filesystem::path> runs;
  for (const std::string& run : splitOnCommas(list)) {
    runs.emplace_back(run);
  }
  return runs;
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
    bool deterministic = false;
    std::string calibration;
    std::string physics;
  };
  auto o = std::make_shared<ReevaluateOptions>();
  CLI::App* reevaluate = app.add_subcommand(
      "reevaluate",
      "Evaluate one individual of a run again, N times (new noise seeds), optionally at "
      "another voltage or surface; the samples are stored with the individual");
  reevaluate->add_option("run", o->run, "run file")->required();
  reevaluate->add_option("--individual", o->individual, "individual id")->required();
  reevaluate->add_option("--times", o->times, "how many evaluations (1..1000)");
  reevaluate->add_option("--voltage", o->voltage_v, fieldHelp(environmentField("voltage_v")));
  reevaluate->add_option("--surface", o->surface, "surface name or file")->check(nonEmpty());
  reevaluate->add_option("--protocol", o->protocol, "p1, p3, p4 or final")->check(nonEmpty());
  reevaluate->add_flag("--deterministic", o->deterministic,
                       "no evaluation noise (friction, start pose, servo position): every walk "
                       "alike");
  reevaluate
      ->add_option("--calibration", o->calibration,
                   "calibration file to walk with instead of the run's own (if it has one)")
      ->check(nonEmpty());
  reevaluate->add_option("--physics", o->physics,
                          "physics engine to walk in: bullet or mujoco (default: the run's)")
      ->check(nonEmpty());
  reevaluate->callback([o] {
    checkRange(o->times, 1, 1000, "--times", "");
    std::optional<PhysicsEngine> physics;
    if (!o->physics.empty()) {
      physics = requirePhysicsOption(o->physics, "--physics");
    }
    const auto store = RunStore::open(o->run, RunAccess::kAnnotate);
    ReevaluationRequest request;
    request.individual = o->individual;
    request.times = o->times;
    request.deterministic = o->deterministic;
    if (!o->surface.empty()) {
      request.surface = resolveSurface(o->surface);
    }
    if (o->voltage_v != 0) {
      request.voltage_v = o->voltage_v;
    }
    request.protocol = o->protocol;
    request.physics = physics;
    if (!o->calibration.empty()) {
      request.calibration = loadCalibration(o->calibration);
    }
    const Reevaluation result = dyret::reevaluate(*store, request);
    const auto& environment = result.environment;
    const std::string& protocol_name = result.protocol;
    const auto& specs = result.objectives;
    const auto samples = result.samples();
    const std::string calibrated =
        result.calibration ? ", calibrated" + (result.calibration->fitted_on.empty()
                                                   ? std::string()
                                                   : " on " + result.calibration->fitted_on)
                           : std::string();
    std::printf("individual %lld, %d re-evaluations (%s, %s V, %s, %s%s)\n",
                static_cast<long long>(o->individual), o->times, environment.surface.name.c_str(),
                formatNumber(environment.voltage_v).c_str(), protocol_name.c_str(),
                physicsEngineName(environment.sim.physics).c_str(), calibrated.c_str());
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const SampleSummary s = summarize(samples[k]);
      std::printf("  %-18s mean %s  sd %s  min %s  median %s  max %s\n", specs[k].name.c_str(),
                  formatFixed(s.mean, 4).c_str(), formatFixed(s.sd, 4).c_str(),
                  formatFixed(s.min, 4).c_str(), formatFixed(s.median, 4).c_str(),
                  formatFixed(s.max, 4).c_str());
    }
  });

  // transfer
  struct TransferOptions {
    std::string run;
    bool all = false;
    int times = 3;
    double tolerance = 0.1;
    bool json = false;
  };
  auto t = std::make_shared<TransferOptions>();
  CLI::App* transfer = app.add_subcommand(
      "transfer",
      "Walk a run's front (or every individual) in both physics engines, the same noise seeds in "
      "each, and flag the gaits whose speed the engines disagree on (the walks are stored with "
      "the individuals as re-evaluations)");
  transfer->add_option("run", t->run, "run file")->required();
  transfer->add_flag("--all", t->all, "every individual, not only the front of all evaluations");
  transfer->add_option("--times", t->times, "walks per individual and engine (1..100)");
  transfer->add_option("--tolerance", t->tolerance,
                       "relative speed difference beyond which a gait is flagged (0..1)");
  transfer->add_flag("--json", t->json, "print JSON");
  transfer->callback([t] {
    checkRange(t->times, 1, 100, "--times", "");
    checkRange(t->tolerance, 0.0, 1.0, "--tolerance", "");
    const auto store = RunStore::open(t->run, RunAccess::kAnnotate);
    const TransferCheck check = checkTransfer(
        *store, t->all, t->times, t->tolerance,
        [&](const TransferRow& row, std::size_t done, std::size_t total) {
          std::cerr << "transfer: " << done << "/" << total << ": individual " << row.individual
                    << ": " << formatFixed(100 * row.disagreement, 1) << " %\n";
          return true;
        });
    const std::string run_engine = physicsEngineName(check.run_engine);
    const std::string other_engine = physicsEngineName(check.other_engine);
    if (t->json) {
      nlohmann::ordered_json out;
      out["run_engine"] = run_engine;
      out["other_engine"] = other_engine;
      out["times"] = check.times;
      out["tolerance"] = check.tolerance;
      out["flagged"] = check.flagged;
      out["individuals"] = nlohmann::ordered_json::array();
      for (const TransferRow& row : check.rows) {
        out["individuals"].push_back({{"individual", row.individual},
                                      {"speed_run_engine", row.speed_run_engine},
                                      {"speed_other_engine", row.speed_other_engine},
                                      {"disagreement", row.disagreement},
                                      {"flagged", row.flagged}});
      }
      std::cout << out.dump(2) << "\n";
      return;
    }
    std::printf("%zu individuals, %d walks each in %s (the run's) and %s\n", check.rows.size(),
                check.times, run_engine.c_str(), other_engine.c_str());
    std::printf("  %10s %14s %14s %12s\n", "individual", (run_engine + " m/min").c_str(),
                (other_engine + " m/min").c_str(), "difference");
    for (const TransferRow& row : check.rows) {
      std::printf("  %10lld %14s %14s %11s%%%s\n", static_cast<long long>(row.individual),
                  formatFixed(row.speed_run_engine, 3).c_str(),
                  formatFixed(row.speed_other_engine, 3).c_str(),
                  formatFixed(100 * row.disagreement, 1).c_str(),
                  row.flagged ? "  flagged" : "");
    }
    std::printf("%d of %zu beyond %s %%: gaits the engines disagree on\n", check.flagged,
                check.rows.size(), formatFixed(100 * check.tolerance, 0).c_str());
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
    const RunComparison comparison = compareRuns(runList(c->a), runList(c->b));
    if (c->json) {
      nlohmann::ordered_json json;
      json["a"] = comparison.runs_a;
      json["b"] = comparison.runs_b;
      json["tests"] = comparisonJson(comparison.values);
      std::cout << json.dump(2) << "\n";
      return;
    }
    printComparisonTable(comparison.values);
  });
}

}  // namespace dyret::cli
