// engine/mpi: evaluations over MPI (OpenMPI). Rank 0 owns the evolution and the run store, the
// one writer; every other rank evaluates what rank 0 sends it, one evaluation at a time, and
// sends back the outcome. Only genes and seeds go out and results come back: no world state.
#pragma once

#include <memory>
#include <string>

#include "engine/evo/evaluation_backend.h"
#include "engine/mpi/evaluation_messages.h"
#include "engine/model/robot_model.h"

namespace dyret::mpi {

/// MPI for the life of one command: initialised on construction, finalised on destruction. On
/// rank 0 the destruction first releases every evaluating rank (also when rank 0 leaves with
/// an error), so that no rank waits for ever.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// On ranks 1..N-1: evaluates what rank 0 sends until it releases this rank.
  void serve();

  /// On rank 0: what ranks 1..N-1 answered to the last setup (makeMpiBackend), in rank order.
  const std::vector<WorkerReady>& lastSetup() const { return ready_; }

 private:
  friend std::unique_ptr<EvaluationBackend> makeMpiBackend(Session&, const ExperimentConfig&,
                                                           const RobotModel&, const std::string&,
                                                           const std::string&, int);
  int rank_{0};
  int size_{1};
  double loaded_s_{-1};   ///< process start to MPI_Init called
  double started_s_{-1};  ///< process start to MPI initialised
  std::vector<WorkerReady> ready_;
};

/// Rank 0's backend: hands the requests to ranks 1..N-1 as they become free (evaluations
/// differ in length: a fall ends early), `in_flight` per rank, and reports each outcome as it
/// arrives. Outcomes are the ranks' own evaluations of the same genes and seeds, so a run is the
/// same, bit for bit, at any rank count. An error on a rank is that evaluation's error here.
/// @param config_text the experiment's text (the run's, when resumed); `config` says what was
///        set on top of it (seed, robot, calibration), which the ranks are told too
/// @throws Error when there is no rank to evaluate on (one process)
std::unique_ptr<EvaluationBackend> makeMpiBackend(Session& session, const ExperimentConfig& config,
                                                  const RobotModel& model,
                                                  const std::string& config_text,
                                                  const std::string& source, int in_flight = 2);

}  // namespace dyret::mpi
