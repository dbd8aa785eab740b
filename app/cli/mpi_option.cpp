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

BackendFactory MpiOption::factory(const std::string& config_text, const std::string& source) {
  mpi::Session* session = session_.get();
  return [session, config_text, source](const ExperimentConfig& config, const RobotModel& model) {
    return mpi::makeMpiBackend(*session, config, model, config_text, source);
  };
}

#else

bool MpiOption::startIsRankZero(bool wanted) {
  if (wanted) {
    throw ConfigError(
        "--mpi: this dyret-cli was built without MPI (install libopenmpi-dev and build again)");
  }
  return true;
}

MpiOption::MpiOption() = default;
MpiOption::~MpiOption() = default;

BackendFactory MpiOption::factory(const std::string&, const std::string&) {
  return {};
}

#endif

}  // namespace dyret::cli
