#include "engine/mpi/mpi_evaluation.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/calibration_file.h"
#include "engine/io/experiment_config.h"
#include "engine/io/robot_revision_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/core/process_identity.h"
#include "engine/mpi/evaluation_messages.h"

namespace dyret::mpi {

namespace {

enum Tag : int { kSetup = 1, kWork = 2, kResult = 3, kRelease = 4, kReady = 5 };

void send(const std::vector<std::uint8_t>& bytes, int to, Tag tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

/// Waits for a message without spinning a core: MPI_Probe busy-polls, and on a machine where
/// the ranks outnumber the cores the waiting rank 0 (or an idle rank) would slow the evaluating
/// ones. A quick answer is caught by polling for 50 us; after that the wait sleeps, at most 1 ms
/// between polls (nothing next to an evaluation of a tenth of a second).
void waitFor(int from, int tag, MPI_Status& status) {
  const auto start = std::chrono::steady_clock::now();
  auto pause = std::chrono::microseconds(20);
  for (;;) {
    int arrived = 0;
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) {
      return;
    }
    if (std::chrono::steady_clock::now() - start > std::chrono::microseconds(50)) {
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(1000));
    }
  }
}

/// The next message from `from` (or any rank), whatever its length.
std::vector<std::uint8_t> receive(int from, int tag, MPI_Status& status) {
  waitFor(from, tag, status);
  int length = 0;
  MPI_Get_count(&status, MPI_BYTE, &length);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(length));
  MPI_Recv(bytes.data(), length, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

/// The experiment as rank 0 runs it, rebuilt from what it sent.
ExperimentConfig configOf(const WorkerSetup& setup) {
  // The robot rank 0 runs on: a config without `robot:` takes it (a run resumed from before
  // revisions, the built-in one); a config that names one (a bundled name or a revision file)
  // says it itself, and it must be the same.
  RobotRevision unnamed;
  if (setup.robot != RobotRevision{}.name) {
    try {
      unnamed = resolveRobotRevision(setup.robot, "robot");
    } catch (const Error&) {
      // not a bundled name: the config's own `robot:` key names its file
    }
  }
  ExperimentConfig config = parseExperimentConfig(setup.config_text, setup.source, unnamed);
  if (config.robot.name != setup.robot) {
    throw Error("the experiment rebuilt here runs on " + config.robot.name + ", rank 0 on " +
                setup.robot);
  }
  config.seed = setup.seed;
  config.threads = 1;  // one evaluation at a time per rank
  if (!setup.calibration_text.empty()) {
    config.calibration = parseCalibration(setup.calibration_text, "calibration");
  }
  return config;
}

class MpiBackend : public EvaluationBackend {
 public:
  MpiBackend(Session& session, std::string name, int in_flight)
      : session_(session), name_(std::move(name)), in_flight_(in_flight) {}

  std::string name() const override { return name_; }

  bool moreOutcomesWaiting() const override {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &arrived, &status);
    return arrived != 0;
  }

  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override {
    std::size_t next = 0;
    int outstanding = 0;
    std::vector<int> queued(static_cast<std::size_t>(session_.size()), 0);  // per rank
    bool halt = false;
    std::exception_ptr error;
    const int ranks = session_.size() - 1;
    // A rank gets a second evaluation queued behind its current one (hiding the round trip)
    // only while more remain than there are ranks: at the end of a batch the last evaluations
    // go to whichever rank is free, not into one rank's queue while another waits.
    const auto feed = [&](int rank) {
      while (!halt && !error && next < requests.size() && queued[std::size_t(rank)] < in_flight_ &&
             (queued[std::size_t(rank)] == 0 || requests.size() - next > std::size_t(ranks))) {
        send(pack(WorkItem{next, requests[next]}), rank, kWork);
        ++next;
        ++outstanding;
        ++queued[std::size_t(rank)];
      }
    };
    for (int rank = 1; rank <= ranks; ++rank) {
      feed(rank);
    }
    // Every evaluation handed out is received, also after an error: no rank is left sending.
    while (outstanding > 0) {
      MPI_Status status;
      const std::vector<std::uint8_t> bytes = receive(MPI_ANY_SOURCE, kResult, status);
      --outstanding;
      --queued[std::size_t(status.MPI_SOURCE)];
      if (!error) {
        try {
          const WorkResult result = unpackResult(bytes);
          if (result.index >= requests.size()) {
            throw Error("rank " + std::to_string(status.MPI_SOURCE) + " answered evaluation " +
                        std::to_string(result.index) + " of " + std::to_string(requests.size()));
          }
          if (result.failed) {
            throw Error("rank " + std::to_string(status.MPI_SOURCE) + ": " + result.error);
          }
          if (!done(result.index, result.outcome)) {
            halt = true;
          }
        } catch (...) {
          error = std::current_exception();
        }
      }
      // The rank that answered first, then any rank left idle by the rule above.
      feed(status.MPI_SOURCE);
      for (int rank = 1; rank <= ranks; ++rank) {
        if (queued[std::size_t(rank)] == 0) {
          feed(rank);
        }
      }
    }
    if (error) {
      std::rethrow_exception(error);
    }
  }

 private:
  Session& session_;
  std::string name_;
  int in_flight_;
};

}  // namespace

Session::Session() {
  loaded_s_ = secondsSinceProcessStart();
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
  }
  // Errors return codes (checked where it matters) rather than aborting every rank.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  started_s_ = secondsSinceProcessStart();
}

Session::~Session() {
  if (rank_ == 0) {
    const std::vector<std::uint8_t> nothing;
    for (int rank = 1; rank < size_; ++rank) {
      send(nothing, rank, kRelease);
    }
  }
  MPI_Finalize();
}

void Session::serve() {
  std::optional<ExperimentConfig> config;
  std::unique_ptr<RobotModel> model;
  std::unique_ptr<EvaluationBackend> backend;
  std::string setup_error = "no setup from rank 0";
  for (;;) {
    MPI_Status status;
    const std::vector<std::uint8_t> bytes = receive(0, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kRelease) {
      return;
    }
    if (status.MPI_TAG == kSetup) {
      const auto start = std::chrono::steady_clock::now();
      try {
        config = configOf(unpackSetup(bytes));
        model = std::make_unique<RobotModel>(loadRobotModel(config->robot.urdfPath()));
        backend = makeSimulationBackend(*config, *model);
        setup_error.clear();
      } catch (const std::exception& e) {
        setup_error = e.what();
      }
      WorkerReady ready;
      ready.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ready.loaded_s = loaded_s_;
      ready.started_s = started_s_;
      ready.error = setup_error;
      send(pack(ready), 0, kReady);
      continue;
    }
    WorkResult result;
    try {
      const WorkItem item = unpackItem(bytes);
      result.index = item.index;
      if (!setup_error.empty()) {
        throw Error(setup_error);
      }
      backend->evaluate({item.request}, [&result](std::size_t, const EvaluationOutcome& outcome) {
        result.outcome = outcome;
        return true;
      });
    } catch (const std::exception& e) {
      result.failed = true;
      result.error = e.what();
    }
    send(pack(result), 0, kResult);
  }
}

std::unique_ptr<EvaluationBackend> makeMpiBackend(Session& session, const ExperimentConfig& config,
                                                  const RobotModel& model,
                                                  const std::string& config_text,
                                                  const std::string& source, int in_flight) {
  if (session.size() < 2) {
    throw ConfigError(
        "--mpi: this is the only process; start it with mpirun -np N (N >= 2: rank 0 keeps the "
        "run, the others evaluate)");
  }
  WorkerSetup setup;
  setup.config_text = config_text;
  setup.source = source;
  setup.robot = config.robot.name;
  setup.calibration_text = config.calibration ? formatCalibration(*config.calibration) : "";
  setup.seed = config.seed;
  const std::vector<std::uint8_t> bytes = pack(setup);
  for (int rank = 1; rank < session.size(); ++rank) {
    send(bytes, rank, kSetup);
  }
  // Every rank says when it is ready (and how long it took); a rank whose setup failed says
  // why with its first evaluation, as the run's policy for evaluation errors wants.
  std::vector<WorkerReady> ready(static_cast<std::size_t>(session.size()));
  for (int answered = 1; answered < session.size(); ++answered) {
    MPI_Status status;
    const std::vector<std::uint8_t> answer = receive(MPI_ANY_SOURCE, kReady, status);
    ready[static_cast<std::size_t>(status.MPI_SOURCE)] = unpackReady(answer);
  }
  ready.erase(ready.begin());  // rank 0 sets nothing up
  session.ready_ = std::move(ready);
  // The ranks evaluate exactly as this process would; its own backend names what that is.
  const std::string name = makeSimulationBackend(config, model)->name();
  return std::make_unique<MpiBackend>(session, name, in_flight);
}

}  // namespace dyret::mpi
