#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/store/run_session.h"

namespace dyret::mpi {
class Session;
}

namespace dyret::cli {

/// `--mpi` of evolve and resume. Made first in the command: with `--mpi` it starts MPI; on the
/// evaluating ranks (1..N-1) it serves evaluations until rank 0 releases them. When it goes out of
/// scope rank 0 releases the ranks (also after an error) and MPI ends.
class MpiOption {
 public:
  MpiOption();
  /// @return false on an evaluating rank, which has served its evaluations: the command ends
  /// @throws ConfigError when this program was built without MPI
  bool startIsRankZero(bool wanted);
  ~MpiOption();

  /// Rank 0's backend: evaluations on the other ranks, which rebuild the experiment from its
  /// text (`source`: its file, for messages).
  /// `in_flight`: evaluations queued per rank (two hide the round trip of a real evaluation).
  BackendFactory factory(const std::string& config_text, const std::string& source,
                         int in_flight = 2);
  /// The number of processes of the job (1 without --mpi).
  int ranks() const;

  /// How long each evaluating rank took to be ready for the last experiment set up on them.
  struct RankStartup {
    double loaded_s{0};   ///< process start to MPI_Init called (< 0: unknown)
    double started_s{0};  ///< process start to MPI initialised (< 0: unknown)
    double setup_s{0};    ///< the experiment rebuilt (robot, simulation)
  };
  std::vector<RankStartup> lastSetup() const;

 private:
  std::unique_ptr<mpi::Session> session_;
};

}  // namespace dyret::cli
