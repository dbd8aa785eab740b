#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/hardware_options.h"
#include "app/cli/mpi_option.h"
#include "engine/core/build_info.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/io/calibration_file.h"
#include "engine/io/experiment_config.h"
#include "engine/io/gait_file.h"
#include "engine/io/json_reports.h"
#include "engine/store/individual_export.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret::cli {

namespace {

std::atomic<bool> g_stop{false};
/// On the robot a signal is an emergency stop: torque off at once, the run stops (resumable).
std::atomic<bool> g_emergency_stop{false};

void onSignal(int) {
  g_stop = true;
  g_emergency_stop = true;
}

/// "[#####-----] 12/64 evaluations  generation 2/8  HV 3.21  ETA 0:45" on stderr.
class ProgressBar {
 public:
  void operator()(const RunProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (!started_) {
      start_ = now;
      first_ = p.evaluations;
      started_ = true;
    }
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::int64_t done = p.evaluations - first_;
    const std::int64_t left = std::max<std::int64_t>(p.evaluations_total - p.evaluations, 0);
    const double eta = done > 0 ? elapsed / done * left : 0.0;
    const int width = 30;
    const int filled =
        p.evaluations_total > 0 ? static_cast<int>(width * p.evaluations / p.evaluations_total) : 0;
    std::string bar(filled, '#');
    bar.resize(width, '-');
    std::fprintf(stderr, "\r[%s] %lld/%lld evaluations  generation %d/%d  HV %s  ETA %d:%02d ",
                 bar.c_str(), static_cast<long long>(p.evaluations),
                 static_cast<long long>(p.evaluations_total),
                 std::min(p.generation + 1, p.generations), p.generations,
                 formatFixed(p.hypervolume, 4).c_str(), static_cast<int>(eta) / 60,
                 static_cast<int>(eta) % 60);
    std::fflush(stderr);
  }
  ~ProgressBar() {
    if (started_) {
      std::fprintf(stderr, "\n");
    }
  }

 private:
  bool started_{false};
  std::chrono::steady_clock::time_point start_;
  std::int64_t first_{0};
};

void runToEnd(RunSession& session) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  RunEnding ending;
  {
    ProgressBar bar;
    ending = runToTheEnd(
        session, &g_stop, [&bar](const RunProgress& p) { bar(p); }, "stopped by a signal");
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!ending.finished) {
    std::fprintf(stderr, "dyret-cli: %s; the run is saved, resume it to continue\n",
                 ending.why.c_str());
  }
  const RunReport report = buildRunReport(*session.store);
  std::printf(
      "{\"run\": \"%s\", \"finished\": %s, \"generations\": %zu, \"evaluations\": %zu, "
      "\"final_hypervolume\": %s}\n",
      session.store->path().c_str(), report.finished ? "true" : "false", report.generations.size(),
      report.evaluations.size(), formatNumber(report.final_hypervolume).c_str());
}

/// --stale-writer-after: when another process's claim on a run counts as abandoned.
void addStaleWriterOption(CLI::App& command, double& seconds) {
  command
      .add_option("--stale-writer-after", seconds,
                  "take a run over from a writer on another host after this many seconds "
                  "without its heartbeat (a dead writer on this host at once; 1..86400)")
      ->check(CLI::Range(1.0, 86400.0));
}

void printReport(const RunReport& r) {
  std::printf(
      "run %s: %s, %zu/%d generations%s, %zu evaluations (%lld retried, %lld discarded, %lld "
      "scored as worst)\n",
      r.path.c_str(), r.problem.c_str(), r.generations.size(), r.generations_planned,
      r.finished ? "" : " (unfinished)", r.evaluations.size(), static_cast<long long>(r.retries),
      static_cast<long long>(r.discarded), static_cast<long long>(r.scored_worst));
  std::string names;
  for (const auto& o : r.objectives) {
    names += "  " + o.name + (o.maximise ? " (max)" : " (min)");
  }
  std::printf("objectives:%s; reference", names.c_str());
  for (double v : r.reference) {
    std::printf(" %s", formatNumber(v).c_str());
  }
  std::printf("\n\ngeneration  evaluations  hypervolume  population (id: objectives)\n");
  for (const auto& g : r.generations) {
    std::printf("%10d  %11lld  %11s ", g.index, static_cast<long long>(g.evaluations),
                formatFixed(g.hypervolume, 5).c_str());
    for (const auto& ind : g.population) {
      std::printf(" %lld:(", static_cast<long long>(ind.id));
      for (std::size_t k = 0; k < ind.objectives.size(); ++k) {
        std::printf("%s%s", k ? ", " : "", formatFixed(ind.objectives[k], 3).c_str());
      }
      std::printf(")");
    }
    std::printf("\n");
  }
  std::printf("\nfinal hypervolume %s; front of all evaluations: %zu individuals\n",
              formatFixed(r.final_hypervolume, 5).c_str(), r.front.size());
  for (std::size_t k = 0; k < r.best.size(); ++k) {
    std::printf("best %s: individual %lld (%s)\n", r.objectives[k].name.c_str(),
                static_cast<long long>(r.best[k].id),
                formatFixed(r.best[k].objectives[k], 4).c_str());
  }
}

}  // namespace

void registerRunCommands(CLI::App& app) {
  // evolve
  struct EvolveOptions {
    std::string config;
    std::string out;
    int threads = 0;
    std::int64_t seed = 0;
    bool overwrite = false;
    double stale_after_s = WriterPolicy{}.stale_after_s;
    std::string calibration;
    bool mpi = false;
    HardwareCliOptions hardware;
  };
  auto e = std::make_shared<EvolveOptions>();
  CLI::App* evolve = app.add_subcommand(
      "evolve",
      "Run an evolution from an experiment config into a run file (progress on stderr, "
      "a JSON summary on stdout); Ctrl-C starts no further evaluation and stops once those in "
      "flight are recorded");
  evolve->add_option("config", e->config, "experiment config (YAML)")->required();
  evolve->add_option("--out", e->out, "run file to create (SQLite)")->required();
  CLI::Option* evolve_threads = evolve->add_option(
      "--threads", e->threads, "evaluation threads (1..256; results do not depend on it)");
  CLI::Option* evolve_seed =
      evolve->add_option("--seed", e->seed, "override the config's seed (0..2147483647)");
  evolve->add_option("--calibration", e->calibration,
                     "calibration file (from calibrate) for every evaluation; the run keeps it")
      ->check(nonEmpty());
  evolve->add_flag("--mpi", e->mpi,
                   "under mpirun: rank 0 keeps the run file, ranks 1..N-1 evaluate (results as "
                   "in one process)");
  evolve->add_flag("--overwrite", e->overwrite,
                   "replace an existing run file (never one another process writes)");
  addStaleWriterOption(*evolve, e->stale_after_s);
  e->hardware.addTo(*evolve);
  evolve->callback([e, evolve_threads, evolve_seed] {
    MpiOption mpi;
    if (!mpi.startIsRankZero(e->mpi)) {
      return;  // an evaluating rank: done
    }
    if (e->mpi && e->hardware.hardware()) {
      throw ConfigError("--mpi: one robot is evaluated by one process (leave out --mpi)");
    }
    g_stop = g_emergency_stop = false;
    hw::SupervisedRobotBackend* robot_backend = nullptr;
    BackendFactory backend = e->hardware.factory(&g_emergency_stop, &robot_backend);
    const auto file = readWholeFile(e->config);
    if (!file) {
      throw ConfigError(e->config + ": no such file or not readable");
    }
    const std::string& text = *file;
    ExperimentConfig config = parseExperimentConfig(text, e->config);
    if (e->mpi) {
      backend = mpi.factory(text, e->config);
    }
    if (evolve_threads->count() > 0) {
      checkRange(e->threads, 1, 256, "--threads", "");
      config.threads = e->threads;
    }
    if (evolve_seed->count() > 0) {
      checkRange(double(e->seed), 0, 2147483647, "--seed", "");
      config.seed = static_cast<std::uint64_t>(e->seed);
    }
    if (!e->calibration.empty()) {
      if (e->hardware.hardware()) {
        throw ConfigError("--calibration: the robot itself needs no calibration of a simulation");
      }
      config.calibration = loadCalibration(e->calibration);
      checkCalibrationRobot(*config.calibration, config.robot.name, e->calibration);
    }
    if (e->hardware.hardware()) {
      config.threads = 1;  // one robot
    }
    auto session =
        startRun(e->out, config, text, e->overwrite, backend, WriterPolicy{e->stale_after_s});
    if (robot_backend) {
      robot_backend->attachToRun(*session->store, {});
    }
    runToEnd(*session);
  });

  // resume
  struct ResumeOptions {
    std::string run;
    int threads = 0;
    double stale_after_s = WriterPolicy{}.stale_after_s;
    bool mpi = false;
    HardwareCliOptions hardware;
  };
  auto r = std::make_shared<ResumeOptions>();
  CLI::App* resume = app.add_subcommand("resume", "Continue a stopped or killed run where it was");
  resume->add_option("run", r->run, "run file")->required();
  CLI::Option* resume_threads =
      resume->add_option("--threads", r->threads, "evaluation threads (1..256)");
  resume->add_flag("--mpi", r->mpi,
                   "under mpirun: rank 0 keeps the run file, ranks 1..N-1 evaluate");
  addStaleWriterOption(*resume, r->stale_after_s);
  r->hardware.addTo(*resume);
  resume->callback([r, resume_threads] {
    MpiOption mpi;
    if (!mpi.startIsRankZero(r->mpi)) {
      return;  // an evaluating rank: done
    }
    if (r->mpi && r->hardware.hardware()) {
      throw ConfigError("--mpi: one robot is evaluated by one process (leave out --mpi)");
    }
    g_stop = g_emergency_stop = false;
    if (resume_threads->count() > 0) {
      checkRange(r->threads, 1, 256, "--threads", "");
    }
    hw::SupervisedRobotBackend* robot_backend = nullptr;
    BackendFactory backend = r->hardware.factory(&g_emergency_stop, &robot_backend);
    {
      // A run is resumed on the backend it was made with.
      auto manifest = RunStore::open(r->run, RunAccess::kRead)->manifest();
      const std::string made_with = manifest["backend"];
      if (r->mpi) {
        // The ranks parse the text the run keeps, as resuming here does.
        backend = mpi.factory(manifest["config"], r->run + " (config)");
      }
      if ((made_with == "hardware") != r->hardware.hardware()) {
        throw ConfigError(r->run + ": the run was made with the " + made_with +
                          " backend; resume it with --backend " +
                          (made_with == "hardware" ? "hardware" : "simulation"));
      }
    }
    std::optional<int> threads;
    if (resume_threads->count() > 0) {
      threads = r->threads;
    }
    if (r->hardware.hardware())
      threads = 1;
    auto session = resumeRun(r->run, threads, backend, WriterPolicy{r->stale_after_s});
    if (robot_backend) {
      robot_backend->attachToRun(*session->store, session->resumed_in_flight);
    }
    if (!session->resumed_in_flight.empty()) {
      std::fprintf(stderr, "resume: %zu individuals of this generation still to evaluate\n",
                   session->resumed_in_flight.size());
    }
    runToEnd(*session);
  });

  // note
  struct NoteOptions {
    std::string run;
    std::int64_t individual = 0;
    std::string text;
  };
  auto n = std::make_shared<NoteOptions>();
  CLI::App* note = app.add_subcommand(
      "note", "Attach an operator's note to an individual of a run (also while it runs)");
  note->add_option("run", n->run, "run file")->required();
  note->add_option("--individual", n->individual, "individual id")->required();
  note->add_option("--text", n->text, "the note")->required();
  note->callback([n] {
    if (n->text.empty() || n->text.size() > 2000) {
      throw ConfigError("--text: a note needs 1..2000 characters");
    }
    const auto store = RunStore::open(n->run, RunAccess::kAnnotate);
    requireIndividual(*store, n->run, n->individual);
    store->recordEvent(EventKind::kNote, n->individual, n->text);
  });

  // report
  struct ReportOptions {
    std::string run;
    bool json = false;
    std::string plot;
  };
  auto p = std::make_shared<ReportOptions>();
  CLI::App* report = app.add_subcommand(
      "report",
      "Per generation the hypervolume and the population, the front, the best individual "
      "per objective");
  report->add_option("run", p->run, "run file")->required();
  report->add_flag("--json", p->json, "print JSON");
  report->add_option("--plot", p->plot,
                     "also draw the fronts and the hypervolume (FILE.svg or FILE.png)");
  report->callback([p] {
    const auto store = RunStore::open(p->run, RunAccess::kRead);
    const RunReport run_report = buildRunReport(*store);
    if (!p->plot.empty()) {
      writeRunPlot(run_report, p->plot);
    }
    if (p->json) {
      std::cout << runReportJson(run_report) << "\n";
    } else {
      printReport(run_report);
    }
  });

  // export
  struct ExportOptions {
    std::string run;
    std::int64_t individual = 0;
    std::string out;
    std::string to = "yaml";
  };
  auto x = std::make_shared<ExportOptions>();
  CLI::App* exporter =
      app.add_subcommand("export", "Write one individual of a run as a gait file, with provenance");
  exporter->add_option("run", x->run, "run file")->required();
  exporter->add_option("--individual", x->individual, "individual id")->required();
  exporter->add_option("--out", x->out, "gait file to write")->required();
  exporter->add_option("--to", x->to, "yaml, json or dyret-ros");
  exporter->callback([x] {
    const GaitFormat format = requireGaitFormat(x->to);
    const auto store = RunStore::open(x->run, RunAccess::kRead);
    requireIndividual(*store, x->run, x->individual);  // names the --individual option
    const GaitFile file =
        exportIndividual(*store, x->run, x->individual, "dyret-workbench " + programVersion());
    saveGaitFile(file, x->out, format);
  });
}

}  // namespace dyret::cli
