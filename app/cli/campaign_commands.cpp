#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/cli/campaign_output.h"
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/mpi_option.h"
#include "engine/campaign/campaign_plots.h"
#include "engine/campaign/campaign_runner.h"
#include "engine/core/error.h"
#include "engine/raster/svg_to_png.h"

namespace dyret::cli {

namespace {

std::atomic<bool> g_campaign_stop{false};

void onCampaignSignal(int) {
  g_campaign_stop = true;
}

/// Runs' events on their own lines, and one line of progress over all runs on stderr.
class CampaignProgress {
 public:
  void operator()(const CampaignEvent& e) {
    const auto now = std::chrono::steady_clock::now();
    if (!started_) {
      start_ = now;
      first_ = e.evaluations;
      started_ = true;
    }
    using Kind = CampaignEvent::Kind;
    if (e.kind == Kind::kReevaluated) {
      ++walks_;
      if (now - last_ < std::chrono::milliseconds(200)) {
        return;
      }
      last_ = now;
      std::fprintf(stderr, "\r%-100s\rre-evaluation: %d walks, last %s %s ", "", walks_,
                   e.run.c_str(), e.detail.c_str());
      std::fflush(stderr);
      return;
    }
    if (e.kind != Kind::kProgress) {
      const char* what = e.kind == Kind::kStarted           ? "started"
                         : e.kind == Kind::kResumed         ? "resumed"
                         : e.kind == Kind::kAlreadyFinished ? "finished before"
                         : e.kind == Kind::kFinished        ? "finished"
                         : e.kind == Kind::kStopped         ? "stopped"
                                                            : "failed";
      std::fprintf(stderr, "\r%-100s\r%s %s%s%s\n", "", what, e.run.c_str(),
                   e.detail.empty() ? "" : ": ", e.detail.c_str());
    } else if (now - last_ < std::chrono::milliseconds(200)) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::int64_t done = e.evaluations - first_;
    const std::int64_t left = std::max<std::int64_t>(e.evaluations_total - e.evaluations, 0);
    const double eta = done > 0 ? elapsed / double(done) * double(left) : 0.0;
    const int width = 30;
    const int filled =
        e.evaluations_total > 0 ? static_cast<int>(width * e.evaluations / e.evaluations_total) : 0;
    std::string bar(filled, '#');
    bar.resize(width, '-');
    std::fprintf(stderr, "\r[%s] %d/%d runs  %lld/%lld evaluations  ETA %d:%02d ", bar.c_str(),
                 e.runs_finished, e.runs_total, static_cast<long long>(e.evaluations),
                 static_cast<long long>(e.evaluations_total), static_cast<int>(eta) / 60,
                 static_cast<int>(eta) % 60);
    std::fflush(stderr);
  }
  ~CampaignProgress() {
    if (started_) {
      std::fprintf(stderr, "\n");
    }
  }

 private:
  bool started_{false};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  std::int64_t first_{0};
  int walks_{0};
};

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) {
    throw ConfigError("--plot: " + path.string() + " cannot be written");
  }
}

}  // namespace

void registerCampaignCommands(CLI::App& app) {
  struct CampaignOptions {
    std::string file;
    std::string out;
    int jobs = 1;
    int threads = 1;
    bool mpi = false;
  };
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* campaign = app.add_subcommand(
      "campaign",
      "Run a campaign (a grid of runs over one experiment, `format: dyret-campaign/1`) into a "
      "folder, several runs at once; run it again to resume. Also: campaign status DIR, "
      "campaign report DIR");
  campaign->add_option("campaign", o->file, "campaign file (YAML)");
  campaign->add_option("--out", o->out, "campaign folder (made, or the one made before)");
  CLI::Option* jobs =
      campaign->add_option("--jobs", o->jobs, "runs at once (1..256; results do not depend on it)");
  campaign->add_option("--threads", o->threads,
                       "evaluation threads of each run (1..256; results do not depend on it)");
  campaign->add_flag("--mpi", o->mpi,
                     "under mpirun: the runs one after another, each run's evaluations "
                     "on ranks 1..N-1");

  struct StatusOptions {
    std::string dir;
    bool json = false;
  };
  auto s = std::make_shared<StatusOptions>();
  CLI::App* status = campaign->add_subcommand(
      "status", "Which runs of a campaign are done, how far the others are");
  status->add_option("dir", s->dir, "campaign folder")->required();
  status->add_flag("--json", s->json, "print JSON");
  status->callback([s] {
    const CampaignFolder folder = openCampaignFolder(s->dir);
    const auto runs = campaignStatus(folder);
    if (s->json) {
      std::cout << campaignStatusJson(s->dir, runs) << "\n";
    } else {
      printCampaignStatus(s->dir, runs);
    }
  });

  struct ReportOptions {
    std::string dir;
    bool json = false;
    std::string plot;
  };
  auto r = std::make_shared<ReportOptions>();
  CLI::App* report = campaign->add_subcommand(
      "report",
      "Per group the hypervolume over evaluations (median, quartiles), the best group per budget, "
      "final populations compared (Mann-Whitney U + Holm, Cliff's delta, linear discriminants), "
      "the leg length used");
  report->add_option("dir", r->dir, "campaign folder")->required();
  report->add_flag("--json", r->json, "print JSON");
  report->add_option("--plot", r->plot, "also draw the plots into this folder (SVG and PNG)")
      ->check(nonEmpty());
  report->callback([r] {
    const CampaignFolder folder = openCampaignFolder(r->dir);
    const CampaignReport result = buildCampaignReport(folder);
    if (!r->plot.empty()) {
      std::error_code error;
      std::filesystem::create_directories(r->plot, error);
      if (error) {
        throw ConfigError("--plot: " + r->plot + ": cannot be made (" + error.message() + ")");
      }
      for (const auto& [name, svg] : campaignPlotsSvg(result)) {
        const std::filesystem::path stem = std::filesystem::path(r->plot) / name;
        writeText(stem.string() + ".svg", svg);
        writeSvgAsPng(svg, stem.string() + ".png");
      }
    }
    if (r->json) {
      std::cout << campaignReportJson(result) << "\n";
    } else {
      printCampaignReport(result);
    }
  });

  campaign->callback([o, campaign, jobs] {
    if (!campaign->get_subcommands().empty()) {
      return;  // status or report
    }
    if (o->file.empty() || o->out.empty()) {
      throw ConfigError(
          "campaign: give a campaign file and --out DIR (or: campaign status DIR, "
          "campaign report DIR)");
    }
    checkRange(o->jobs, 1, 256, "--jobs", "");
    checkRange(o->threads, 1, 256, "--threads", "");
    MpiOption mpi;
    if (!mpi.startIsRankZero(o->mpi)) {
      return;  // an evaluating rank: done
    }
    if (o->mpi && jobs->count() > 0 && o->jobs > 1) {
      throw ConfigError("--jobs: with --mpi the runs go one after another, each over all ranks");
    }
    const CampaignFolder folder = prepareCampaignFolder(o->file, o->out);
    CampaignRunOptions options;
    options.jobs = o->mpi ? 1 : o->jobs;
    options.threads_per_run = o->threads;
    options.stop = &g_campaign_stop;
    if (o->mpi) {
      options.backend = [&mpi, &folder](const PlannedRun& run) {
        return mpi.factory(run.config_text,
                           (folder.dir / "campaign.yaml").string() + ": run " + run.name);
      };
    }
    g_campaign_stop = false;
    std::signal(SIGINT, onCampaignSignal);
    std::signal(SIGTERM, onCampaignSignal);
    CampaignOutcome outcome;
    {
      CampaignProgress progress;
      options.on_event = [&progress](const CampaignEvent& e) { progress(e); };
      outcome = runCampaign(folder, options);
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (outcome.stopped) {
      std::fprintf(stderr, "dyret-cli: the campaign was stopped; run it again to resume\n");
    }
    std::printf(
        "{\"campaign\": \"%s\", \"runs\": %d, \"finished\": %d, \"stopped\": %s, "
        "\"failed\": %zu}\n",
        o->out.c_str(), outcome.total, outcome.finished, outcome.stopped ? "true" : "false",
        outcome.failures.size());
    if (!outcome.failures.empty()) {
      for (const auto& failure : outcome.failures) {
        std::fprintf(stderr, "dyret-cli: %s\n", failure.c_str());
      }
      throw ConfigError("campaign: " + std::to_string(outcome.failures.size()) +
                        " run(s) failed (named above); the others are done");
    }
  });
}

}  // namespace dyret::cli
