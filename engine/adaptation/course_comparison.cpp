#include "engine/adaptation/course_comparison.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "engine/core/error.h"
#include "engine/core/parallel_for.h"

namespace dyret {

namespace {

struct CellRecord {
  double cot_sum{0.0};
  int upright{0};
  int fell{0};
  double mean() const { return cot_sum / upright; }
};

/// [surface][cell] of the walks.
std::map<std::string, std::array<CellRecord, 25>> recordsBySurface(
    const std::vector<BaselineWalk>& walks) {
  std::map<std::string, std::array<CellRecord, 25>> records;
  for (const BaselineWalk& w : walks) {
    CellRecord& r = records[w.surface][static_cast<std::size_t>(w.cell)];
    if (w.status == "ok" && w.cost_of_transport) {
      r.cot_sum += *w.cost_of_transport;
      ++r.upright;
    } else {
      ++r.fell;
    }
  }
  return records;
}

}  // namespace

std::optional<GridCell> bestStaticCell(const std::vector<BaselineWalk>& walks) {
  const auto records = recordsBySurface(walks);
  std::optional<GridCell> best;
  double best_mean = 0.0;
  for (int index = 0; index < 25; ++index) {
    double sum = 0.0;
    bool out = records.empty();
    for (const auto& [surface, cells] : records) {
      const CellRecord& r = cells[static_cast<std::size_t>(index)];
      if (r.fell > 0 || r.upright == 0) {
        out = true;
        break;
      }
      sum += r.mean();
    }
    const double mean = sum / static_cast<double>(std::max<std::size_t>(records.size(), 1));
    if (!out && (!best || mean < best_mean)) {
      best = GridCell::ofIndex(index);
      best_mean = mean;
    }
  }
  return best;
}

OracleCells bestCellPerSurface(const std::vector<BaselineWalk>& walks) {
  OracleCells oracle;
  for (const auto& [surface, cells] : recordsBySurface(walks)) {
    const bool any_steady = std::any_of(cells.begin(), cells.end(), [](const CellRecord& r) {
      return r.fell == 0 && r.upright > 0;
    });
    std::optional<int> best;
    for (int index = 0; index < 25; ++index) {
      const CellRecord& r = cells[static_cast<std::size_t>(index)];
      if (r.upright == 0 || (any_steady && r.fell > 0)) {
        continue;
      }
      if (!best || r.mean() < cells[static_cast<std::size_t>(*best)].mean()) {
        best = index;
      }
    }
    if (best) {
      oracle[surface] = GridCell::ofIndex(*best);
    }
  }
  return oracle;
}

std::vector<double> CourseComparison::costs(std::size_t policy) const {
  std::vector<double> values;
  for (const AdaptationRun& run : runs[policy]) {
    if (run.cost_of_transport) {
      values.push_back(*run.cost_of_transport);
    }
  }
  return values;
}

std::vector<Surface> unseenSurfaces(const std::vector<BaselineWalk>& baseline,
                                    const std::vector<Surface>& surfaces) {
  std::set<std::string> seen;
  for (const BaselineWalk& w : baseline) {
    seen.insert(w.surface);
  }
  std::vector<Surface> unseen;
  for (const Surface& s : surfaces) {
    if (seen.insert(s.name).second) {
      unseen.push_back(s);
    }
  }
  return unseen;
}

OracleCells oracleCells(const RobotModel& model, const BaselinePlan& plan,
                        const std::vector<BaselineWalk>& baseline,
                        const std::vector<Surface>& surfaces, int threads,
                        const std::function<void()>& walked) {
  struct SweepJob {
    Surface surface;
    int cell;
    int seed;
  };
  std::vector<SweepJob> sweep;
  for (const Surface& s : unseenSurfaces(baseline, surfaces)) {
    for (int cell = 0; cell < 25; ++cell) {
      for (int seed = 1; seed <= plan.seeds; ++seed) {
        sweep.push_back({s, cell, seed});
      }
    }
  }
  std::vector<BaselineWalk> walks = baseline;
  walks.resize(baseline.size() + sweep.size());
  parallelFor(sweep.size(), threads, [&](std::size_t i) {
    walks[baseline.size() + i] = walkBaselineCell(model, plan, GridCell::ofIndex(sweep[i].cell),
                                                  sweep[i].surface, sweep[i].seed);
    if (walked) {
      walked();
    }
  });
  return bestCellPerSurface(walks);
}

PolicySummary CourseComparison::summary(std::size_t policy) const {
  PolicySummary s;
  std::vector<double> overall;
  double leg_move_s = 0.0;
  for (const AdaptationRun& run : runs[policy]) {
    s.falls += run.falls;
    s.completed += run.completed ? 1 : 0;
    if (run.overall_cost_of_transport) {
      overall.push_back(*run.overall_cost_of_transport);
    }
    for (const AdaptationIteration& it : run.iterations) {
      leg_move_s += it.transition_s;
    }
  }
  s.cot = summarize(costs(policy));
  s.overall_cot = summarize(overall);
  s.leg_move_s = runs[policy].empty() ? 0.0 : leg_move_s / static_cast<double>(runs[policy].size());
  return s;
}

ComparisonReport compareAdaptation(const RobotModel& model, const ComparisonPlan& plan,
                                   const std::vector<BaselineWalk>& baseline, int threads,
                                   const std::function<void(int, int)>& progress) {
  ComparisonReport report;
  const auto static_cell = bestStaticCell(baseline);
  if (!static_cell) {
    throw ConfigError("the baseline has no cell that walked every surface upright");
  }
  report.static_cell = *static_cell;

  std::vector<Surface> surfaces;
  for (const auto& course : plan.courses) {
    const std::vector<Surface> own = course->surfaces();
    surfaces.insert(surfaces.end(), own.begin(), own.end());
  }
  const int total =
      static_cast<int>(unseenSurfaces(baseline, surfaces).size()) * 25 * plan.baseline.seeds +
      static_cast<int>(plan.courses.size()) * plan.seeds * 3;
  int done = 0;
  std::mutex mutex;
  const auto tick = [&] {
    std::lock_guard lock(mutex);
    ++done;
    if (progress) {
      progress(done, total);
    }
  };
  for (const Surface& s : unseenSurfaces(baseline, surfaces)) {
    report.unseen_surfaces.push_back(s.name);
  }
  report.oracle = oracleCells(model, plan.baseline, baseline, surfaces, threads, tick);

  const CotMapModel map = baselineModel(baseline);
  struct RunJob {
    std::size_t course;
    std::size_t policy;
    int seed;
  };
  std::vector<RunJob> jobs;
  report.courses.resize(plan.courses.size());
  for (std::size_t c = 0; c < plan.courses.size(); ++c) {
    report.courses[c].course = plan.courses[c]->name;
    for (std::size_t p = 0; p < kComparedPolicies.size(); ++p) {
      report.courses[c].runs[p].resize(static_cast<std::size_t>(plan.seeds));
      for (int seed = 1; seed <= plan.seeds; ++seed) {
        jobs.push_back({c, p, seed});
      }
    }
  }
  parallelFor(jobs.size(), threads, [&](std::size_t i) {
    const RunJob& job = jobs[i];
    const auto& course = plan.courses[job.course];
    SimulatedCourseWalker walker(model, plan.baseline.robot, course,
                                 static_cast<std::uint64_t>(job.seed));
    AdaptationSettings settings = plan.settings;
    settings.course_length_m = course->lengthM();
    report.courses[job.course].runs[job.policy][static_cast<std::size_t>(job.seed - 1)] =
        runAdaptation(walker, kComparedPolicies[job.policy], report.static_cell, map, report.oracle,
                      settings, model.totalMassKg());
    tick();
  });

  std::vector<double> p_values;
  for (const CourseComparison& course : report.courses) {
    const std::vector<double> adaptive = course.costs(0);
    for (std::size_t other : {std::size_t{1}, std::size_t{2}}) {
      const std::vector<double> b = course.costs(other);
      PolicyTest t;
      t.course = course.course;
      t.a = AdaptationPolicy::kAdaptive;
      t.b = kComparedPolicies[other];
      if (!adaptive.empty() && !b.empty()) {
        t.test = mannWhitneyU(adaptive, b);
        t.cliffs_delta = cliffsDelta(adaptive, b);
      }
      p_values.push_back(t.test.p_value);
      report.tests.push_back(t);
    }
  }
  const std::vector<double> holm = holmAdjust(p_values);
  for (std::size_t i = 0; i < report.tests.size(); ++i) {
    report.tests[i].holm_p = holm[i];
  }
  return report;
}

}  // namespace dyret
