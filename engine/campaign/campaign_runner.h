#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/campaign/campaign_folder.h"
#include "engine/store/run_session.h"

namespace dyret {

/// What happened to one run of a campaign, or how far the campaign is.
struct CampaignEvent {
  enum class Kind {
    kStarted,
    kResumed,
    kAlreadyFinished,
    kFinished,
    kStopped,
    kFailed,
    kProgress,
    kReevaluated  ///< one walk of the re-evaluation (detail: "individual N, CONDITION")
  };
  Kind kind{Kind::kProgress};
  std::string run;     ///< the run's name (empty for kProgress)
  std::string detail;  ///< why it stopped or failed
  int runs_finished{0};
  int runs_total{0};
  std::int64_t evaluations{0};  ///< told in all runs so far
  std::int64_t evaluations_total{0};
};

struct CampaignRunOptions {
  int jobs{1};             ///< runs at once (each a core when `threads` is 1)
  int threads_per_run{1};  ///< evaluation threads of each run (results do not depend on it)
  const std::atomic<bool>* stop{nullptr};  ///< set: start nothing more, end the runs resumable
  /// The backend of a run (e.g. evaluations over MPI); empty: the simulation.
  std::function<BackendFactory(const PlannedRun&)> backend;
  /// Called for every event, one at a time (from the job threads).
  std::function<void(const CampaignEvent&)> on_event;
};

struct CampaignOutcome {
  int finished{0};  ///< runs that are finished now (also those finished before)
  int total{0};
  bool stopped{false};
  std::vector<std::string> failures;  ///< "NAME: reason", in grid order
  bool reevaluated{false};            ///< the campaign's re-evaluation is complete (or it has none)
};

/// Runs every unfinished run of the campaign: a run not started is started, a stopped or killed
/// one is resumed, a finished one is left as it is. `jobs` runs go at once; a run that fails
/// (a damaged file, a run file of another config) is reported and the others go on. Every run is
/// its own config's run, so the results do not depend on `jobs`. When every run is finished, the
/// campaign's re-evaluation (if any) makes the walks it has not made yet.
CampaignOutcome runCampaign(const CampaignFolder& folder, const CampaignRunOptions& options);

}  // namespace dyret
