#include "engine/campaign/campaign_runner.h"

#include <mutex>
#include <thread>

#include "engine/campaign/campaign_reevaluation.h"
#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_report_builder.h"

namespace dyret {

namespace {

/// The shared state of the job threads.
class CampaignJobs {
 public:
  CampaignJobs(const CampaignFolder& folder, const CampaignRunOptions& options)
      : folder_(folder),
        options_(options),
        done_(folder.plan.runs.size(), 0),
        planned_(folder.plan.runs.size(), 0),
        failures_(folder.plan.runs.size()) {
    for (std::size_t i = 0; i < planned_.size(); ++i) {
      planned_[i] = folder.plan.runs[i].evaluations_planned;
    }
  }

  void work() {
    while (true) {
      std::size_t index = 0;
      {
        std::lock_guard lock(mutex_);
        if (next_ >= folder_.plan.runs.size() || stopping()) {
          return;
        }
        index = next_++;
      }
      runOne(index);
    }
  }

  CampaignOutcome outcome() const {
    CampaignOutcome out;
    out.finished = finished_;
    out.total = static_cast<int>(folder_.plan.runs.size());
    out.stopped = stopped_;
    for (const auto& failure : failures_) {
      if (!failure.empty()) {
        out.failures.push_back(failure);
      }
    }
    return out;
  }

 private:
  bool stopping() const { return stopped_ || (options_.stop && options_.stop->load()); }

  void emit(CampaignEvent::Kind kind, const std::string& run, const std::string& detail = {}) {
    // Called with mutex_ held.
    if (!options_.on_event) {
      return;
    }
    CampaignEvent event{kind, run, detail, finished_, static_cast<int>(folder_.plan.runs.size()),
                        0,    0};
    for (std::size_t i = 0; i < done_.size(); ++i) {
      event.evaluations += done_[i];
      event.evaluations_total += planned_[i];
    }
    options_.on_event(event);
  }

  void runOne(std::size_t index) {
    const PlannedRun& run = folder_.plan.runs[index];
    try {
      auto session = openSession(index);
      if (!session) {
        return;  // finished before
      }
      const auto progress = [this, index](const RunProgress& p) {
        std::lock_guard lock(mutex_);
        done_[index] = p.evaluations;
        emit(CampaignEvent::Kind::kProgress, {});
      };
      const RunEnding ending =
          runToTheEnd(*session, options_.stop, progress, "the campaign was stopped");
      std::lock_guard lock(mutex_);
      if (ending.finished) {
        ++finished_;
        emit(CampaignEvent::Kind::kFinished, run.name);
      } else {
        stopped_ = true;
        emit(CampaignEvent::Kind::kStopped, run.name, ending.why);
      }
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      failures_[index] = run.name + ": " + e.what();
      emit(CampaignEvent::Kind::kFailed, run.name, e.what());
    }
  }

  /// The run's session, started or resumed; null when it was finished before.
  std::unique_ptr<RunSession> openSession(std::size_t index) {
    const PlannedRun& run = folder_.plan.runs[index];
    const auto path = folder_.runPath(run);
    const BackendFactory backend = options_.backend ? options_.backend(run) : BackendFactory{};
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      ExperimentConfig config = parseExperimentConfig(
          run.config_text, (folder_.dir / "campaign.yaml").string() + ": run " + run.name);
      config.threads = options_.threads_per_run;
      auto session = startRun(path, config, run.config_text, false, backend);
      std::lock_guard lock(mutex_);
      emit(CampaignEvent::Kind::kStarted, run.name);
      return session;
    }
    {
      const auto store = RunStore::open(path, RunAccess::kRead);
      if (store->manifest()["config"] != run.config_text) {
        throw ConfigError(path.string() +
                          ": was made from another config than this campaign's run (move it "
                          "away to run it again)");
      }
      const RunReport report = buildRunReport(*store);
      std::lock_guard lock(mutex_);
      done_[index] = static_cast<std::int64_t>(report.evaluations.size());
      if (report.finished) {
        ++finished_;
        emit(CampaignEvent::Kind::kAlreadyFinished, run.name);
        return nullptr;
      }
    }
    auto session = resumeRun(path, options_.threads_per_run, backend);
    std::lock_guard lock(mutex_);
    emit(CampaignEvent::Kind::kResumed, run.name);
    return session;
  }

  const CampaignFolder& folder_;
  const CampaignRunOptions& options_;
  std::mutex mutex_;
  std::size_t next_{0};
  int finished_{0};
  bool stopped_{false};
  std::vector<std::int64_t> done_;
  std::vector<std::int64_t> planned_;
  std::vector<std::string> failures_;
};

}  // namespace

CampaignOutcome runCampaign(const CampaignFolder& folder, const CampaignRunOptions& options) {
  if (options.jobs < 1 || options.threads_per_run < 1) {
    throw ConfigError("campaign: jobs and threads per run are at least 1");
  }
  CampaignJobs jobs(folder, options);
  std::vector<std::thread> threads;
  const std::size_t count =
      std::min<std::size_t>(static_cast<std::size_t>(options.jobs), folder.plan.runs.size());
  for (std::size_t i = 1; i < count; ++i) {
    threads.emplace_back([&jobs] { jobs.work(); });
  }
  jobs.work();
  for (auto& thread : threads) {
    thread.join();
  }
  CampaignOutcome outcome = jobs.outcome();
  outcome.reevaluated = !folder.plan.spec.reevaluation;
  if (outcome.stopped || outcome.finished < outcome.total || outcome.reevaluated) {
    return outcome;
  }
  std::mutex events;
  try {
    outcome.reevaluated = runReevaluations(
        folder, options.jobs, options.stop,
        [&](const std::string& run, std::int64_t individual, const std::string& condition) {
          std::lock_guard lock(events);
          if (options.on_event) {
            CampaignEvent event;
            event.kind = CampaignEvent::Kind::kReevaluated;
            event.run = run;
            event.detail = "individual " + std::to_string(individual) + ", " + condition;
            event.runs_finished = outcome.finished;
            event.runs_total = outcome.total;
            options.on_event(event);
          }
        });
    outcome.stopped = !outcome.reevaluated;
  } catch (const std::exception& e) {
    outcome.failures.push_back(std::string("re-evaluation: ") + e.what());
  }
  return outcome;
}

}  // namespace dyret
