// dyret-cli terrain adapt / terrain compare: the P6 adaptation loop on a course in simulation,
// and its comparison with the best static morphology and the oracle.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/adaptation/course_comparison.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/io/course_file.h"
#include "engine/model/urdf_loader.h"

namespace dyret::cli {

namespace {

/// "F,T" in mm, a cell of the grid (femur 0..50 by 12.5, tibia 0..80 by 20).
GridCell parseCell(const std::string& text) {
  const std::vector<std::string> parts = splitOnCommas(text);
  try {
    if (parts.size() == 2) {
      std::size_t used_f = 0, used_t = 0;
      const double f = std::stod(parts[0], &used_f);
      const double t = std::stod(parts[1], &used_t);
      const double fi = f / 12.5, ti = t / 20.0;
      if (used_f == parts[0].size() && used_t == parts[1].size() && fi >= 0 && fi <= 4 && ti >= 0 &&
          ti <= 4 && fi == std::round(fi) && ti == std::round(ti)) {
        return {static_cast<int>(fi), static_cast<int>(ti)};
      }
    }
  } catch (const std::exception&) {
  }
  throw ConfigError("--start: '" + text +
                    "' is not FEMUR,TIBIA of the grid (mm: femur 0, 12.5 .. 50; tibia 0, 20 .. "
                    "80), e.g. 25,40");
}

nlohmann::ordered_json optionalJson(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json runJson(const AdaptationRun& run, std::uint64_t seed) {
  nlohmann::ordered_json iterations = nlohmann::json::array();
  for (const AdaptationIteration& it : run.iterations) {
    iterations.push_back({{"iteration", it.iteration},
                          {"cell", it.cell.index()},
                          {"femur_extension_mm", it.cell.femurExtensionMm()},
                          {"tibia_extension_mm", it.cell.tibiaExtensionMm()},
                          {"start_m", it.start_m},
                          {"surface", it.surface},
                          {"fell", it.measured.fell},
                          {"distance_m", it.measured.distance_m},
                          {"duration_s", it.measured.duration_s},
                          {"energy_j", it.measured.energy_j},
                          {"cot", optionalJson(it.measured.cost_of_transport)},
                          {"roughness_mse_mm2", optionalJson(it.measured.roughness_mse_mm2)},
                          {"hardness", optionalJson(it.measured.hardness)},
                          {"next_cell", it.next.index()},
                          {"predicted_next_cot", optionalJson(it.predicted_next_cot)},
                          {"transition_walks", it.transition_walks},
                          {"transition_distance_m", it.transition_distance_m},
                          {"transition_energy_j", it.transition_energy_j},
                          {"transition_s", it.transition_s}});
  }
  return {{"policy", std::string(policyName(run.policy))},
          {"seed", seed},
          {"completed", run.completed},
          {"distance_m", run.distance_m},
          {"duration_s", run.duration_s},
          {"energy_j", run.energy_j},
          {"measured_distance_m", run.measured_distance_m},
          {"measured_energy_j", run.measured_energy_j},
          {"falls", run.falls},
          {"cot", optionalJson(run.cost_of_transport)},
          {"overall_cot", optionalJson(run.overall_cost_of_transport)},
          {"iterations", iterations}};
}

/// Refuses an --out whose folder does not exist before any walk is made.
void checkOutPath(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!parent.empty() && !std::filesystem::is_directory(parent, error)) {
    throw ConfigError("--out: " + path + ": no such folder " + parent.string());
  }
}

void writeJsonFile(const std::string& path, const nlohmann::ordered_json& json) {
  std::ofstream out(path);
  out << json.dump(2) << "\n";
  if (!out) {
    throw ConfigError("--out: cannot write " + path);
  }
}

std::string cellText(GridCell c) {
  return formatFixed(c.femurExtensionMm(), 1) + "/" + formatFixed(c.tibiaExtensionMm(), 0);
}

std::string fixedOrDash(const std::optional<double>& v, int decimals) {
  return v ? formatFixed(*v, decimals) : "-";
}

void progressLine(int done, int total, std::chrono::steady_clock::time_point start,
                  const char* what) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "\r%d/%d %s  %s s ", done, total, what, formatFixed(elapsed, 0).c_str());
  std::fflush(stderr);
}

void registerAdapt(CLI::App& terrain) {
  struct Options {
    std::string course;
    std::string model;
    std::string policy = "adaptive";
    std::string start;
    std::int64_t seed = 1;
    int max_iterations = 96;
    int threads = 1;
    std::string out;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = terrain.add_subcommand(
      "adapt",
      "Walk a terrain course in simulation adapting the legs as the robot did (P6): after each "
      "measured walk, query the baseline's map with the sensed roughness and hardness, move to "
      "the best neighbouring cell if it predicts a lower cost of transport than measured, walk "
      "while the legs move (1 mm/s), and add the walk to the map");
  cmd->add_option("course", o->course, "a bundled course (mixed, mixed-unseen) or a course file")
      ->required();
  cmd->add_option("--model", o->model, "baseline file (from terrain baseline)")
      ->required()
      ->check(nonEmpty());
  cmd->add_option("--policy", o->policy,
                  "adaptive (the robot's rule), static (the start cell all the way) or oracle "
                  "(the best cell for the terrain under the robot, changed at no cost)");
  cmd->add_option("--start", o->start,
                  "start cell FEMUR,TIBIA (mm; default: the baseline's best all-round cell)")
      ->check(nonEmpty());
  cmd->add_option("--seed", o->seed, "the course's bumps and the walks' noise (1..1e9)");
  cmd->add_option("--max-iterations", o->max_iterations,
                  "measured walks at most (1..1000; the robot's experiment: 96)");
  cmd->add_option("--threads", o->threads,
                  "walks at once for the oracle's sweep of unseen surfaces (1..256)");
  cmd->add_option("--out", o->out, "also write the run as JSON to this file")->check(nonEmpty());
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    AdaptationPolicy policy = AdaptationPolicy::kAdaptive;
    if (o->policy == "static") {
      policy = AdaptationPolicy::kStatic;
    } else if (o->policy == "oracle") {
      policy = AdaptationPolicy::kOracle;
    } else if (o->policy != "adaptive") {
      throw ConfigError("--policy: '" + o->policy + "' is not adaptive, static or oracle");
    }
    checkRange(double(o->seed), 1, 1e9, "--seed", "");
    checkRange(o->max_iterations, 1, 1000, "--max-iterations", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    std::optional<GridCell> start;
    if (!o->start.empty()) {
      start = parseCell(o->start);
    }
    if (!o->out.empty()) {
      checkOutPath(o->out);
    }
    const auto course = std::make_shared<const Course>(resolveCourse(o->course, "course"));
    const auto store = BaselineStore::open(o->model);
    const std::vector<BaselineWalk> walks = store->walks();
    const BaselinePlan plan = planOfBaseline(store->manifest(), o->model);
    if (!start) {
      start = bestStaticCell(walks);
      if (!start) {
        throw ConfigError(o->model + ": no cell walked every surface upright; give --start");
      }
    }
    const RobotModel model = loadRobotModel(plan.robot.urdfPath());
    OracleCells oracle;
    if (policy == AdaptationPolicy::kOracle) {
      const auto begun = std::chrono::steady_clock::now();
      const std::vector<Surface> surfaces = course->surfaces();
      const int sweep = static_cast<int>(unseenSurfaces(walks, surfaces).size()) * 25 * plan.seeds;
      int swept = 0;
      oracle = oracleCells(model, plan, walks, surfaces, o->threads, [&] {
        progressLine(++swept, sweep, begun, "walks for the oracle's unseen surfaces");
      });
      if (sweep > 0) {
        std::fprintf(stderr, "\n");
      }
    }
    AdaptationSettings settings = adaptationSettingsFor(plan, o->max_iterations);
    settings.course_length_m = course->lengthM();
    SimulatedCourseWalker walker(model, plan.robot, course, static_cast<std::uint64_t>(o->seed));
    if (!o->json) {
      std::printf("course %s (%s m), %s from %s, seed %lld\n", course->name.c_str(),
                  formatFixed(course->lengthM(), 1).c_str(),
                  std::string(policyName(policy)).c_str(), cellText(*start).c_str(),
                  static_cast<long long>(o->seed));
      std::printf("%4s %7s %-14s %11s %9s %8s %7s  %-11s %9s %s\n", "walk", "at m", "surface",
                  "femur/tibia", "rough", "hard", "COT", "next", "predicted", "leg-move walks");
    }
    const AdaptationRun run = runAdaptation(
        walker, policy, *start, baselineModel(walks), oracle, settings, model.totalMassKg(),
        [&](const AdaptationIteration& it) {
          if (o->json) {
            return;
          }
          std::printf(
              "%4d %7s %-14s %11s %9s %8s %7s  %-11s %9s %d\n", it.iteration,
              formatFixed(it.start_m, 2).c_str(), it.surface.c_str(), cellText(it.cell).c_str(),
              fixedOrDash(it.measured.roughness_mse_mm2, 2).c_str(),
              fixedOrDash(it.measured.hardness, 1).c_str(),
              it.measured.fell ? "fell" : fixedOrDash(it.measured.cost_of_transport, 2).c_str(),
              cellText(it.next).c_str(), fixedOrDash(it.predicted_next_cot, 2).c_str(),
              it.transition_walks);
          std::fflush(stdout);
        });
    nlohmann::ordered_json json = runJson(run, static_cast<std::uint64_t>(o->seed));
    json["course"] = course->name;
    json["course_length_m"] = course->lengthM();
    json["baseline"] = o->model;
    json["start_cell"] = start->index();
    if (!o->out.empty()) {
      writeJsonFile(o->out, json);
    }
    if (o->json) {
      std::cout << json.dump(2) << "\n";
      return;
    }
    std::printf(
        "%s: %s m in %s s, %s J, %d falls; cost of transport %s over the measured "
        "walks (%s with the walks while the legs moved)%s\n",
        run.completed ? "course done" : "stopped before the end",
        formatFixed(run.distance_m, 2).c_str(), formatFixed(run.duration_s, 0).c_str(),
        formatFixed(run.energy_j, 0).c_str(), run.falls,
        fixedOrDash(run.cost_of_transport, 3).c_str(),
        fixedOrDash(run.overall_cost_of_transport, 3).c_str(),
        run.completed ? "" : " (the course's end was not reached)");
  });
}

void registerCompare(CLI::App& terrain) {
  struct Options {
    std::string courses;
    std::string model;
    int seeds = 10;
    int threads = 1;
    int max_iterations = 96;
    std::string out;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = terrain.add_subcommand(
      "compare",
      "Compare the adaptive legs with the best all-round static morphology of the baseline and "
      "the oracle (the best cell per terrain) on courses over seeds: each run's cost of "
      "transport over the whole course, Mann-Whitney U with Holm's correction, energy saved");
  cmd->add_option("courses", o->courses, "comma-separated courses (bundled names or files)")
      ->required();
  cmd->add_option("--model", o->model, "baseline file (from terrain baseline)")
      ->required()
      ->check(nonEmpty());
  cmd->add_option("--seeds", o->seeds, "runs per course and policy (2..100; P6 asks >= 10)");
  cmd->add_option("--threads", o->threads, "runs at once (1..256)");
  cmd->add_option("--max-iterations", o->max_iterations, "measured walks per run at most");
  cmd->add_option("--out", o->out, "also write the comparison as JSON to this file")
      ->check(nonEmpty());
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    checkRange(o->seeds, 2, 100, "--seeds", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    checkRange(o->max_iterations, 1, 1000, "--max-iterations", "");
    if (!o->out.empty()) {
      checkOutPath(o->out);
    }
    ComparisonPlan plan;
    for (const std::string& name : splitOnCommas(o->courses)) {
      plan.courses.push_back(std::make_shared<const Course>(resolveCourse(name, "courses")));
    }
    const auto store = BaselineStore::open(o->model);
    const std::vector<BaselineWalk> walks = store->walks();
    plan.baseline = planOfBaseline(store->manifest(), o->model);
    plan.seeds = o->seeds;
    plan.settings = adaptationSettingsFor(plan.baseline, o->max_iterations);
    const RobotModel model = loadRobotModel(plan.baseline.robot.urdfPath());
    const auto begun = std::chrono::steady_clock::now();
    const ComparisonReport report = compareAdaptation(
        model, plan, walks, o->threads,
        [&](int done, int total) { progressLine(done, total, begun, "runs and walks"); });
    std::fprintf(stderr, "\n");
    nlohmann::ordered_json json;
    json["baseline"] = o->model;
    json["static_cell"] = report.static_cell.index();
    nlohmann::ordered_json oracle;
    for (const auto& [surface, cell] : report.oracle) {
      oracle[surface] = cell.index();
    }
    json["oracle_cells"] = oracle;
    json["unseen_surfaces"] = report.unseen_surfaces;
    nlohmann::ordered_json courses = nlohmann::json::array();
    for (const CourseComparison& c : report.courses) {
      nlohmann::ordered_json policies;
      for (std::size_t p = 0; p < kComparedPolicies.size(); ++p) {
        const PolicySummary s = c.summary(p);
        policies[std::string(policyName(kComparedPolicies[p]))] = {
            {"runs", c.runs[p].size()},
            {"completed", s.completed},
            {"falls", s.falls},
            {"cot_median", s.cot.median},
            {"cot_min", s.cot.min},
            {"cot_max", s.cot.max},
            {"cot_mean", s.cot.mean},
            {"overall_cot_median", s.overall_cot.median},
            {"leg_move_s_mean", s.leg_move_s},
            {"cot", c.costs(p)}};
      }
      courses.push_back({{"course", c.course}, {"policies", policies}});
    }
    json["courses"] = courses;
    nlohmann::ordered_json tests = nlohmann::json::array();
    for (const PolicyTest& t : report.tests) {
      tests.push_back({{"course", t.course},
                       {"a", std::string(policyName(t.a))},
                       {"b", std::string(policyName(t.b))},
                       {"u", t.test.u},
                       {"p", t.test.p_value},
                       {"holm_p", t.holm_p},
                       {"cliffs_delta", t.cliffs_delta}});
    }
    json["tests"] = tests;
    if (!o->out.empty()) {
      writeJsonFile(o->out, json);
    }
    if (o->json) {
      std::cout << json.dump(2) << "\n";
      return;
    }
    std::printf("static cell (best all-round in the baseline): femur/tibia %s mm\n",
                cellText(report.static_cell).c_str());
    std::printf("oracle cells:");
    for (const auto& [surface, cell] : report.oracle) {
      std::printf(" %s %s", surface.c_str(), cellText(cell).c_str());
    }
    std::printf("\n");
    if (!report.unseen_surfaces.empty()) {
      std::printf("surfaces the baseline never walked (oracle from extra walks):");
      for (const std::string& s : report.unseen_surfaces) {
        std::printf(" %s", s.c_str());
      }
      std::printf("\n");
    }
    std::printf(
        "\n| course | policy | runs | COT median (measured walks) | min | max | energy saved vs "
        "static | COT median with leg-moving walks | leg-moving walks per run | falls |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const CourseComparison& c : report.courses) {
      const double static_median = c.summary(1).cot.median;
      for (std::size_t p = 0; p < kComparedPolicies.size(); ++p) {
        const PolicySummary s = c.summary(p);
        const std::string saved =
            p == 1 || static_median <= 0
                ? "-"
                : formatFixed(100.0 * (static_median - s.cot.median) / static_median, 1) + " %";
        std::printf("| %s | %s | %d | %s | %s | %s | %s | %s | %s s | %d |\n", c.course.c_str(),
                    std::string(policyName(kComparedPolicies[p])).c_str(), s.cot.n,
                    formatFixed(s.cot.median, 3).c_str(), formatFixed(s.cot.min, 3).c_str(),
                    formatFixed(s.cot.max, 3).c_str(), saved.c_str(),
                    formatFixed(s.overall_cot.median, 3).c_str(),
                    formatFixed(s.leg_move_s, 0).c_str(), s.falls);
      }
    }
    std::printf(
        "\n| course | test | U | p | Holm p | Cliff's delta |\n| --- | --- | --- | --- | --- | --- "
        "|\n");
    for (const PolicyTest& t : report.tests) {
      std::printf("| %s | %s vs %s | %s | %s | %s | %s |\n", t.course.c_str(),
                  std::string(policyName(t.a)).c_str(), std::string(policyName(t.b)).c_str(),
                  formatFixed(t.test.u, 1).c_str(), formatFixed(t.test.p_value, 4).c_str(),
                  formatFixed(t.holm_p, 4).c_str(), formatFixed(t.cliffs_delta, 2).c_str());
    }
  });
}

}  // namespace

void registerTerrainAdaptation(CLI::App& terrain) {
  registerAdapt(terrain);
  registerCompare(terrain);
}

}  // namespace dyret::cli
