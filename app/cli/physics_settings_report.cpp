#include "app/cli/physics_settings_report.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "engine/core/format.h"
#include "engine/eval/simulation_benchmark.h"

namespace dyret::cli {

namespace {

double smallest(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
}

std::vector<double> relativeErrors(const std::vector<SeededDifference>& cells) {
  std::vector<double> errors;
  for (const SeededDifference& cell : cells)
    errors.push_back(cell.rel_err);
  return errors;
}

std::string percent(double fraction) {
  return formatFixed(100 * fraction, 1);
}

}  // namespace

std::string upperBoundText(const SeededDifference& difference) {
  if (!difference.has_interval)
    return "-";
  return "<" + percent(difference.rel_err_upper95) + "%" + (difference.apart ? " *" : "");
}

nlohmann::ordered_json seededDifferenceJson(const SeededDifference& difference) {
  nlohmann::ordered_json json;
  json["rel_err"] = difference.rel_err;
  json["rel_err_upper95"] = difference.has_interval
                                ? nlohmann::ordered_json(difference.rel_err_upper95)
                                : nlohmann::ordered_json(nullptr);
  json["apart"] = difference.apart;
  return json;
}

void printPhysicsSettings(const PhysicsSettingsComparison& table) {
  std::printf(
      "physics settings (p3 on the convergence table's cells, %d noise seeds each, one core; %d "
      "rounds, min / median)\n"
      "against the reference %s s, %d iterations; error = |a - b| / max(a, b) of the cell means, "
      "worst cell (target: speed-up >= 2.5, errors <= 1 %%);\n"
      "95 %% bound: the worst cell's upper bound on that error from the seeds' paired "
      "differences; apart: cells where the seeds show the setting off the reference\n",
      table.seeds, table.repeats, formatNumber(table.reference.time_step_s).c_str(),
      table.reference.solver_iterations);
  std::size_t name_width = std::string_view("setting").size();
  for (const PhysicsSettingRow& row : table.rows)
    name_width = std::max(name_width, row.setting.name.size());
  const int width = int(name_width);
  std::printf("  %-*s %15s %13s %8s %10s %11s %13s %6s %6s\n", width, "setting", "steps/s",
              "real-time", "speed-up", "iter/step", "speed/stab.", "95% bound", "apart", "falls");
  for (const PhysicsSettingRow& row : table.rows) {
    const std::string steps =
        formatFixed(smallest(row.steps_per_s), 0) + " / " + formatFixed(median(row.steps_per_s), 0);
    const std::string rtf = formatFixed(smallest(row.real_time_factors), 0) + " / " +
                            formatFixed(median(row.real_time_factors), 0);
    const std::string errors =
        percent(row.worst_speed_rel_err) + "/" + percent(row.worst_stability_rel_err) + "%";
    const bool bounded = table.seeds > 1;
    const std::string bounds = bounded ? percent(row.worst_speed_rel_err_upper95) + "/" +
                                             percent(row.worst_stability_rel_err_upper95) + "%"
                                       : "-";
    std::printf("  %-*s %15s %13s %7sx %10s %11s %13s %6s %6d\n", width, row.setting.name.c_str(),
                steps.c_str(), rtf.c_str(), formatFixed(row.speedup_median, 2).c_str(),
                formatFixed(row.iterations_per_step, 2).c_str(), errors.c_str(), bounds.c_str(),
                bounded ? std::to_string(row.cells_apart).c_str() : "-", row.falls);
  }
  // Every setting's error cell by cell: where a setting loses its fidelity.
  std::printf(
      "  per setting and cell, speed / stability error in %% (* where the seeds show it "
      "apart from the reference):\n  %-*s",
      width, "");
  for (std::size_t c = 0; c < table.cell_names.size(); ++c)
    std::printf(" %11s", ("c" + std::to_string(c + 1)).c_str());
  std::printf("\n");
  for (const PhysicsSettingRow& row : table.rows) {
    std::printf("  %-*s", width, row.setting.name.c_str());
    for (std::size_t c = 0; c < row.cell_speed.size(); ++c) {
      const bool apart = row.cell_speed[c].apart || row.cell_stability[c].apart;
      std::printf(" %11s", (percent(row.cell_speed[c].rel_err) + "/" +
                            percent(row.cell_stability[c].rel_err) + (apart ? "*" : " "))
                               .c_str());
    }
    std::printf("\n");
  }
  std::printf(
      "  per cell (c1, c2, ...), speed / stability error of the default (95 %% bound; * apart), "
      "and the reference's seed-to-seed scatter of the speed (sd / mean):\n");
  if (!table.rows.empty()) {
    const PhysicsSettingRow& today = table.rows.front();
    for (std::size_t c = 0; c < table.cell_names.size(); ++c) {
      std::printf(
          "    c%-2zu %-26s %5s %% %-9s / %5s %% %-9s (reference %s m/min, stability %s, "
          "scatter %s %%)\n",
          c + 1, table.cell_names[c].c_str(), percent(today.cell_speed[c].rel_err).c_str(),
          upperBoundText(today.cell_speed[c]).c_str(),
          percent(today.cell_stability[c].rel_err).c_str(),
          upperBoundText(today.cell_stability[c]).c_str(),
          formatFixed(table.reference_speed[c], 3).c_str(),
          formatFixed(table.reference_stability[c], 4).c_str(),
          percent(table.reference_speed_scatter[c]).c_str());
    }
  }
}

nlohmann::ordered_json physicsSettingsJson(const PhysicsSettingsComparison& table) {
  nlohmann::ordered_json json;
  json["seeds"] = table.seeds;
  json["rounds"] = table.repeats;
  json["reference"] = {{"time_step_s", table.reference.time_step_s},
                       {"solver_iterations", table.reference.solver_iterations}};
  json["cells"] = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < table.cell_names.size(); ++c) {
    json["cells"].push_back({{"cell", table.cell_names[c]},
                             {"reference_speed_m_per_min", table.reference_speed[c]},
                             {"reference_stability", table.reference_stability[c]},
                             {"reference_speed_scatter", table.reference_speed_scatter[c]}});
  }
  json["settings"] = nlohmann::ordered_json::array();
  for (const PhysicsSettingRow& row : table.rows) {
    json["settings"].push_back(
        {{"name", row.setting.name},
         {"time_step_s", row.setting.time_step_s},
         {"solver_iterations", row.setting.solver_iterations},
         {"solver_residual_threshold", row.setting.solver_residual_threshold},
         {"solver_warm_start", row.setting.solver_warm_start},
         {"servo_drive", row.setting.servo_drive == ServoDrive::kJointTorque ? "torque" : "motor"},
         {"steps_per_s", row.steps_per_s},
         {"real_time_factors", row.real_time_factors},
         {"speedup_median", row.speedup_median},
         {"iterations_per_step", row.iterations_per_step},
         {"worst_speed_rel_err", row.worst_speed_rel_err},
         {"worst_stability_rel_err", row.worst_stability_rel_err},
         {"worst_speed_rel_err_upper95", row.worst_speed_rel_err_upper95},
         {"worst_stability_rel_err_upper95", row.worst_stability_rel_err_upper95},
         {"cells_apart", row.cells_apart},
         {"cell_speed_rel_err", relativeErrors(row.cell_speed)},
         {"cell_stability_rel_err", relativeErrors(row.cell_stability)},
         {"falls", row.falls}});
  }
  return json;
}

}  // namespace dyret::cli
