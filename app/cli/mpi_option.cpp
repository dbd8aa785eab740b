#include "app/cli/mpi_option.h"

#include "engine/core/error.h"
#ifdef DYRET_WITH_MPI
#include "engine/mpi/mpi_evaluation.h"
#endif

namespace dyret::cli {

#ifdef DYRET_WITH_MPI

bool MpiOption::startIsRankZero(bool wanted) {
  if (!wanted) {
    return true;
  }
  session_ = std::make_unique<mpi::Session>();
  if (session_->rank() > 0) {
    session_->serve();
    return false;
  }
  return true;
}

MpiOption::MpiOption() = default;
MpiOption::~MpiOption() = default;

int MpiOption::ranks() const {
  return session_ ? session_->size() : 1;
}

std::vector<MpiOption::RankStartup> MpiOption::lastSetup() const {
  std::vector<RankStartup> startups;
  if (session_) {
    for (const mpi::WorkerReady& ready : session_->lastSetup()) {
      startups.push_back({ready.loaded_s, ready.started_s, ready.setup_s});
    }
  }
  return startups;
}

BackendFactory MpiOption::factory(const std::string& config_text, const std::string& source,
                                  int in_flight) {
  mpi::Session* session = session_.get();
  return [session, config_text, source, in_flight](const ExperimentConfig& config,
                                                   const RobotModel& model) {
    return mpi::makeMpiBackend(*session, config, model, config_text, source, in_flight);
  };
}

#else

}  // namespace dyret::cli

namespace dyret::mpi {
class Session {};  // never made without MPI; defined so that its unique_ptr can be destroyed
}  // namespace dyret::mpi

namespace dyret::cli {

bool MpiOption::startIsRankZero(bool wanted) {
  if (wanted) {
    throw ConfigError(
        "--mpi: this dyret-cli was built without MPI (install libopenmpi-dev and build again)");
  }
  return true;
}

MpiOption::MpiOption() = default;
MpiOption::~MpiOption() = default;

BackendFactory MpiOption::factory(const std::string&, const std::string&, int) {
  return {};
}

std::vector<MpiOption::RankStartup> MpiOption::lastSetup() const {
  return {};
}

#endif

}  // namespace dyret::cli
