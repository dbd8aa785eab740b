#include "app/cli/campaign_output.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/comparison_output.h"
#include "engine/core/format.h"

namespace dyret::cli {

namespace {

using Json = nlohmann::ordered_json;

std::string quartileText(const Quartiles& q, int digits) {
  return formatFixed(q.median, digits) + " [" + formatFixed(q.q25, digits) + ", " +
         formatFixed(q.q75, digits) + "]";
}

Json quartileJson(const std::optional<Quartiles>& q) {
  if (!q) {
    return nullptr;
  }
  return {{"median", q->median}, {"q25", q->q25}, {"q75", q->q75}, {"n", q->n}};
}

Json testJson(const MannWhitneyResult& test) {
  return {{"u", test.u}, {"p", test.p_value}, {"exact", test.exact}};
}

}  // namespace

void printCampaignStatus(const std::string& dir, const std::vector<CampaignRunStatus>& runs) {
  std::size_t width = 3;
  for (const auto& run : runs) {
    width = std::max(width, run.name.size());
  }
  std::printf("%-*s  %-12s %21s  %s\n", static_cast<int>(width), "run", "state", "evaluations",
              "hypervolume");
  int finished = 0;
  std::int64_t done = 0;
  std::int64_t planned = 0;
  for (const auto& run : runs) {
    std::printf("%-*s  %-12s %10lld/%-10lld  %s\n", static_cast<int>(width), run.name.c_str(),
                stateName(run.state), static_cast<long long>(run.evaluations),
                static_cast<long long>(run.evaluations_planned),
                run.state == CampaignRunStatus::State::kUnreadable
                    ? run.problem.c_str()
                    : (run.evaluations > 0 ? formatFixed(run.hypervolume, 4).c_str() : "-"));
    finished += run.state == CampaignRunStatus::State::kFinished ? 1 : 0;
    done += run.evaluations;
    planned += run.evaluations_planned;
  }
  std::printf("\n%s: %d of %zu runs finished, %lld of %lld evaluations\n", dir.c_str(), finished,
              runs.size(), static_cast<long long>(done), static_cast<long long>(planned));
}

std::string campaignStatusJson(const std::string& dir, const std::vector<CampaignRunStatus>& runs) {
  Json json;
  json["campaign"] = dir;
  json["runs"] = Json::array();
  for (const auto& run : runs) {
    Json entry = {{"name", run.name},
                  {"group", run.group},
                  {"state", stateName(run.state)},
                  {"evaluations", run.evaluations},
                  {"evaluations_planned", run.evaluations_planned},
                  {"hypervolume", run.hypervolume}};
    if (!run.problem.empty()) {
      entry["problem"] = run.problem;
    }
    json["runs"].push_back(entry);
  }
  return json.dump(2);
}

void printCampaignReport(const CampaignReport& report) {
  int runs = 0;
  int finished = 0;
  int planned = 0;
  for (const auto& g : report.groups) {
    runs += static_cast<int>(g.runs.size());
    finished += g.runs_finished;
    planned += g.runs_planned;
  }
  std::printf("campaign %s (%s): %zu groups, %d of %d runs finished, %d started\n\n",
              report.name.c_str(), report.dir.c_str(), report.groups.size(), finished, planned,
              runs);
  std::size_t width = 5;
  for (const auto& g : report.groups) {
    width = std::max(width, g.name.size());
  }
  std::printf("%-*s  %5s  %-28s  %-26s  %s\n", static_cast<int>(width), "group", "runs",
              "final hypervolume [IQR]", "leg length used % [IQR]", "objectives");
  for (const auto& g : report.groups) {
    std::printf("%-*s  %2d/%-2d  %-28s  %-26s  %s\n", static_cast<int>(width), g.name.c_str(),
                g.runs_finished, g.runs_planned,
                g.final_hypervolume ? quartileText(*g.final_hypervolume, 4).c_str() : "-",
                g.length_used_percent ? quartileText(*g.length_used_percent, 1).c_str() : "-",
                g.objectives.c_str());
  }
  if (!report.budgets.empty()) {
    std::printf("\nbest group per evaluation budget (median hypervolume of its runs there)\n");
    for (const auto& b : report.budgets) {
      const auto& [best, q] = b.groups.front();
      std::printf("%8lld evaluations: %s  %s", static_cast<long long>(b.budget), best.c_str(),
                  quartileText(q, 4).c_str());
      if (b.best_vs_next) {
        std::printf("  vs %s %s: p %s, Cliff's delta %s", b.groups[1].first.c_str(),
                    formatFixed(b.groups[1].second.median, 4).c_str(),
                    formatFixed(b.best_vs_next->p_value, 4).c_str(),
                    formatFixed(b.cliffs_delta, 3).c_str());
      }
      std::printf("\n");
    }
  }
  for (const auto& c : report.comparisons) {
    std::printf("\nfinal populations: A = %s, B = %s\n", c.a.c_str(), c.b.c_str());
    printComparisonTable(c.values.values);
    for (const auto& [genes, d] : c.discriminants) {
      const std::string label = genes == "all" ? "all" : "the " + genes;
      if (!d.defined) {
        std::printf("discriminant of %s genes: none (no gene varies)\n", label.c_str());
        continue;
      }
      std::printf(
          "discriminant of %s genes: leave-one-out accuracy %s %%, projections p %s, "
          "Cliff's delta %s\n  weights:",
          label.c_str(), formatFixed(100.0 * d.leave_one_out_accuracy, 0).c_str(),
          formatFixed(d.test.p_value, 4).c_str(), formatFixed(d.cliffs_delta, 3).c_str());
      for (std::size_t k = 0; k < d.names.size(); ++k) {
        std::printf(" %s %s", d.names[k].c_str(), formatFixed(d.weights[k], 3).c_str());
      }
      std::printf("\n");
    }
  }
  for (const auto& r : report.reevaluations) {
    std::printf("\nre-evaluation of %s: median per condition (walks)\n", r.group.c_str());
    for (const auto& ind : r.individuals) {
      std::printf("  %s individual %lld, evolved", ind.run.c_str(), static_cast<long long>(ind.id));
      for (std::size_t k = 0; k < r.objectives.size(); ++k) {
        std::printf(" %s %s", r.objectives[k].c_str(), formatFixed(ind.evolved[k], 3).c_str());
      }
      std::printf("\n");
      for (std::size_t c = 0; c < r.conditions.size(); ++c) {
        std::printf("    %-12s", r.conditions[c].c_str());
        for (std::size_t k = 0; k < r.objectives.size(); ++k) {
          const auto& samples = ind.samples[c][k];
          std::printf(" %s %s (%zu)", r.objectives[k].c_str(),
                      samples.empty() ? "-" : formatFixed(summarize(samples).median, 3).c_str(),
                      samples.size());
        }
        std::printf("\n");
      }
    }
    for (const auto& c : r.comparisons) {
      std::printf("  %s %lld %-18s %s vs %s: p %s, p (Holm) %s, Cliff's delta %s%s\n",
                  c.run.c_str(), static_cast<long long>(c.individual), c.objective.c_str(),
                  c.a.c_str(), c.b.c_str(), formatFixed(c.test.p_value, 4).c_str(),
                  formatFixed(c.p_holm, 4).c_str(), formatFixed(c.cliffs_delta, 3).c_str(),
                  c.p_holm < 0.05 ? "  *" : "");
    }
  }
  if (!report.notes.empty()) {
    std::printf("\n");
    for (const auto& note : report.notes) {
      std::printf("note: %s\n", note.c_str());
    }
  }
}

std::string campaignReportJson(const CampaignReport& report) {
  Json json;
  json["campaign"] = report.name;
  json["dir"] = report.dir;
  json["groups"] = Json::array();
  for (const auto& g : report.groups) {
    Json band = {{"evaluations", g.hypervolume.evaluations},
                 {"median", g.hypervolume.median},
                 {"q25", g.hypervolume.q25},
                 {"q75", g.hypervolume.q75},
                 {"runs", g.hypervolume.runs}};
    json["groups"].push_back({{"name", g.name},
                              {"runs", g.runs},
                              {"runs_planned", g.runs_planned},
                              {"runs_finished", g.runs_finished},
                              {"objectives", g.objectives},
                              {"hypervolume", band},
                              {"final_hypervolume", quartileJson(g.final_hypervolume)},
                              {"length_used_percent", quartileJson(g.length_used_percent)}});
  }
  json["budgets"] = Json::array();
  for (const auto& b : report.budgets) {
    Json groups = Json::array();
    for (const auto& [name, q] : b.groups) {
      groups.push_back({{"group", name}, {"hypervolume", quartileJson(q)}});
    }
    Json entry = {{"budget", b.budget}, {"best", b.groups.front().first}, {"groups", groups}};
    if (b.best_vs_next) {
      entry["best_vs_next"] = testJson(*b.best_vs_next);
      entry["best_vs_next"]["cliffs_delta"] = b.cliffs_delta;
    }
    json["budgets"].push_back(entry);
  }
  json["comparisons"] = Json::array();
  for (const auto& c : report.comparisons) {
    const Json tests = comparisonJson(c.values.values);
    Json discriminants = Json::object();
    for (const auto& [genes, d] : c.discriminants) {
      Json weights = Json::object();
      for (std::size_t k = 0; k < d.names.size(); ++k) {
        weights[d.names[k]] = d.weights[k];
      }
      discriminants[genes] = {{"defined", d.defined},
                              {"weights", weights},
                              {"leave_one_out_accuracy", d.leave_one_out_accuracy},
                              {"projections", testJson(d.test)},
                              {"cliffs_delta", d.cliffs_delta}};
    }
    json["comparisons"].push_back(
        {{"a", c.a}, {"b", c.b}, {"tests", tests}, {"discriminants", discriminants}});
  }
  json["reevaluations"] = Json::array();
  for (const auto& r : report.reevaluations) {
    Json individuals = Json::array();
    for (const auto& ind : r.individuals) {
      Json conditions = Json::object();
      for (std::size_t c = 0; c < r.conditions.size(); ++c) {
        Json samples = Json::object();
        for (std::size_t k = 0; k < r.objectives.size(); ++k) {
          samples[r.objectives[k]] = ind.samples[c][k];
        }
        conditions[r.conditions[c]] = samples;
      }
      individuals.push_back(
          {{"run", ind.run}, {"id", ind.id}, {"evolved", ind.evolved}, {"samples", conditions}});
    }
    Json tests = Json::array();
    for (const auto& c : r.comparisons) {
      tests.push_back({{"run", c.run},
                       {"individual", c.individual},
                       {"objective", c.objective},
                       {"a", c.a},
                       {"b", c.b},
                       {"u", c.test.u},
                       {"p", c.test.p_value},
                       {"p_holm", c.p_holm},
                       {"cliffs_delta", c.cliffs_delta}});
    }
    json["reevaluations"].push_back({{"group", r.group},
                                     {"objectives", r.objectives},
                                     {"conditions", r.conditions},
                                     {"walks_missing", r.walks_missing},
                                     {"individuals", individuals},
                                     {"tests", tests}});
  }
  json["notes"] = report.notes;
  return json.dump(2);
}

}  // namespace dyret::cli
