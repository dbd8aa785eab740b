// dyret-cli terrain: the P6 baseline (the fixed gait on the 5 × 5 leg-length grid, on terrain
// boxes, with the terrain sensed) and the cost-of-transport map fitted from it.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "engine/adaptation/baseline.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/io/robot_revision_file.h"
#include "engine/io/surface_file.h"
#include "engine/model/urdf_loader.h"

namespace dyret::cli {

namespace {

/// "R,H": roughness (mm²) and hardness (N; 0: not sensed).
std::pair<double, double> parseQuery(const std::string& text) {
  const std::vector<std::string> parts = splitOnCommas(text);
  double r = 0.0, h = 0.0;
  std::size_t used_r = 0, used_h = 0;
  try {
    if (parts.size() == 2) {
      r = std::stod(parts[0], &used_r);
      h = std::stod(parts[1], &used_h);
    }
  } catch (const std::exception&) {
    used_r = 0;
  }
  if (parts.size() != 2 || used_r != parts[0].size() || used_h != parts[1].size() ||
      !std::isfinite(r) || !std::isfinite(h) || r < 0 || h < 0) {
    throw ConfigError("--query: '" + text +
                      "' is not ROUGHNESS,HARDNESS (two numbers >= 0, e.g. 20,90)");
  }
  return {r, h};
}

nlohmann::ordered_json predictionJson(GridCell cell, const CotPrediction& p) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"cell", cell.index()},
          {"femur_extension_mm", cell.femurExtensionMm()},
          {"tibia_extension_mm", cell.tibiaExtensionMm()},
          {"cot", number(p.cot)},
          {"sd_mean", number(p.sd_mean)},
          {"sd_walk", number(p.sd_walk)},
          {"walks", p.samples},
          {"roughness_only", p.roughness_only},
          {"extrapolated", p.extrapolated}};
}

void registerBaseline(CLI::App& terrain) {
  struct Options {
    std::string surfaces;
    std::string out;
    std::string grid = "5x5";
    int seeds = 3;
    int threads = 1;
    std::string protocol = "final";
    std::string robot = "dyret-2019";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = terrain.add_subcommand(
      "baseline",
      "Walk the conservative individual (P6) on every morphology of the 5 x 5 leg-length grid, "
      "on each surface, with several seeds, sensing the terrain; write the walks to a baseline "
      "file (the same command resumes it)");
  cmd->add_option("surfaces", o->surfaces,
                  "comma-separated surfaces: preset names or surface files (e.g. "
                  "concrete,sand,gravel)")
      ->required();
  cmd->add_option("--out", o->out, "baseline file (.db)")->required()->check(nonEmpty());
  cmd->add_option("--grid", o->grid,
                  "the morphology grid: 5x5 (femur 0..50 mm by 12.5, tibia "
                  "0..80 mm by 20, the robot's)");
  cmd->add_option("--seeds", o->seeds, "walks per cell and surface (1..100)");
  cmd->add_option("--threads", o->threads, "walks at once (1..256)");
  cmd->add_option("--protocol", o->protocol, "p1, p3, p4 or final (the robot's 15 s walks)");
  cmd->add_option("--robot", o->robot, "robot revision (dyret-2019: the robot of P6)")
      ->check(nonEmpty());
  cmd->callback([o] {
    if (o->grid != "5x5") {
      throw ConfigError("--grid: '" + o->grid + "': only the robot's 5x5 grid is built");
    }
    checkRange(o->seeds, 1, 100, "--seeds", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    BaselinePlan plan;
    const auto protocol = findProtocol(o->protocol);
    if (!protocol) {
      throw ConfigError("--protocol: '" + o->protocol + "' is not p1, p3, p4 or final");
    }
    plan.protocol = *protocol;
    plan.robot = resolveRobotRevision(o->robot);
    if (plan.robot.limits.femur.max_mm < 50.0 || plan.robot.limits.tibia.max_mm < 80.0) {
      throw ConfigError("--robot: " + plan.robot.name +
                        "'s legs do not reach the grid's 50 mm femur and 80 mm tibia");
    }
    plan.robot.requireTerrainSensors("--robot");
    for (const std::string& name : splitOnCommas(o->surfaces)) {
      plan.surfaces.push_back(resolveSurface(name, "surfaces"));
    }
    plan.seeds = o->seeds;
    const RobotModel model = loadRobotModel(plan.robot.urdfPath());
    const auto store = BaselineStore::createOrResume(o->out, baselineManifest(plan));
    const auto start = std::chrono::steady_clock::now();
    runBaseline(*store, model, plan, o->threads, [&start](int done, int total) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\r%d/%d walks  %s s ", done, total, formatFixed(elapsed, 0).c_str());
      std::fflush(stderr);
    });
    std::fprintf(stderr, "\n");
    std::printf("%s: %zu walks\n", o->out.c_str(), store->walks().size());
  });
}

void registerModel(CLI::App& terrain) {
  struct Options {
    std::string file;
    std::string query;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = terrain.add_subcommand(
      "model",
      "Fit the cost-of-transport map of a baseline (per morphology: a degree-2 polynomial of "
      "roughness and hardness) and show what it knows, or query it for some terrain");
  cmd->add_option("file", o->file, "baseline file (from terrain baseline)")->required();
  cmd->add_option("--query", o->query,
                  "ROUGHNESS,HARDNESS (mm^2, N; hardness 0: the roughness-only model): the 25 "
                  "predictions with their uncertainty")
      ->check(nonEmpty());
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    std::optional<std::pair<double, double>> query;
    if (!o->query.empty()) {
      query = parseQuery(o->query);
    }
    const auto store = BaselineStore::open(o->file);
    const std::vector<BaselineWalk> walks = store->walks();
    const CotMapModel map = baselineModel(walks);
    // Per surface: the features sensed and the walks' cost of transport.
    struct SurfaceSummary {
      int walks = 0, upright = 0;
      double roughness = 0, hardness = 0;
    };
    std::map<std::string, SurfaceSummary> surfaces;
    for (const BaselineWalk& w : walks) {
      SurfaceSummary& s = surfaces[w.surface];
      ++s.walks;
      if (w.status == "ok" && w.cost_of_transport) {
        ++s.upright;
        s.roughness += w.roughness_mse_mm2;
        s.hardness += w.hardness;
      }
    }
    nlohmann::ordered_json json;
    json["baseline"] = o->file;
    json["robot"] = store->manifest().robot;
    json["protocol"] = store->manifest().protocol;
    json["walks"] = walks.size();
    nlohmann::ordered_json surface_json = nlohmann::json::array();
    for (const auto& [name, s] : surfaces) {
      surface_json.push_back({{"surface", name},
                              {"walks", s.walks},
                              {"upright", s.upright},
                              {"roughness_mse_mm2", s.upright ? s.roughness / s.upright : 0.0},
                              {"hardness", s.upright ? s.hardness / s.upright : 0.0}});
    }
    json["surfaces"] = surface_json;
    std::array<CotPrediction, 25> predictions{};
    if (query) {
      predictions = map.predict(query->first, query->second);
      nlohmann::ordered_json cells = nlohmann::json::array();
      int best = -1;
      for (int i = 0; i < 25; ++i) {
        cells.push_back(predictionJson(GridCell::ofIndex(i), predictions[std::size_t(i)]));
        if (predictions[std::size_t(i)].known() &&
            (best < 0 || predictions[std::size_t(i)].cot < predictions[std::size_t(best)].cot)) {
          best = i;
        }
      }
      json["query"] = {{"roughness_mse_mm2", query->first}, {"hardness", query->second}};
      json["predictions"] = cells;
      json["best_cell"] = best < 0 ? nlohmann::json() : nlohmann::json(best);
    }
    if (o->json) {
      std::cout << json.dump(2) << "\n";
      return;
    }
    std::printf("baseline %s: %zu walks (%s, %s)\n", o->file.c_str(), walks.size(),
                store->manifest().robot.c_str(), store->manifest().protocol.c_str());
    for (const auto& s : json["surfaces"]) {
      std::printf("  %-16s %3d walks, %3d upright, roughness %8s mm^2, hardness %7s N\n",
                  s["surface"].get<std::string>().c_str(), s["walks"].get<int>(),
                  s["upright"].get<int>(),
                  formatFixed(s["roughness_mse_mm2"].get<double>(), 2).c_str(),
                  formatFixed(s["hardness"].get<double>(), 1).c_str());
    }
    if (!query) {
      std::printf("query the map with --query ROUGHNESS,HARDNESS\n");
      return;
    }
    std::printf(
        "predicted cost of transport at roughness %s mm^2, hardness %s N "
        "(± sd of the mean; rows tibia, columns femur extension):\n",
        formatFixed(query->first, 2).c_str(), formatFixed(query->second, 1).c_str());
    std::printf("%10s", "");
    for (int f = 0; f < 5; ++f) {
      std::printf("  femur %4s mm  ", formatFixed(12.5 * f, 1).c_str());
    }
    std::printf("\n");
    for (int t = 0; t < 5; ++t) {
      std::printf("tibia %2d mm", 20 * t);
      for (int f = 0; f < 5; ++f) {
        const CotPrediction& p = predictions[std::size_t(GridCell{f, t}.index())];
        if (!p.known()) {
          std::printf("  %-15s", "-");
        } else {
          const std::string sd = std::isfinite(p.sd_mean) ? formatFixed(p.sd_mean, 2) : "inf";
          std::printf("  %6s ± %-6s", formatFixed(p.cot, 2).c_str(), sd.c_str());
        }
      }
      std::printf("\n");
    }
    if (!json["best_cell"].is_null()) {
      const GridCell best = GridCell::ofIndex(json["best_cell"].get<int>());
      std::printf("best: femur %s mm, tibia %s mm\n",
                  formatFixed(best.femurExtensionMm(), 1).c_str(),
                  formatFixed(best.tibiaExtensionMm(), 0).c_str());
    }
  });
}

}  // namespace

void registerTerrainCommands(CLI::App& app) {
  CLI::App* terrain = app.add_subcommand(
      "terrain",
      "Morphology adaptation to terrain (P6): the baseline walks, their map, the adaptation on a "
      "course and its comparison");
  terrain->require_subcommand(1);
  registerBaseline(*terrain);
  registerModel(*terrain);
  registerTerrainAdaptation(*terrain);
}

}  // namespace dyret::cli
