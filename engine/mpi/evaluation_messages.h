// engine/mpi: evaluations over MPI. This file is the wire format of the messages between rank 0
// (the evolution and the run store) and the evaluating ranks; it needs no MPI, so it is tested
// and fuzzed on its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/evo/evaluation_backend.h"

namespace dyret::mpi {

/// What every evaluating rank needs to evaluate as rank 0 would: the experiment as its config
/// text says, with what the command line or the run file set on top of it.
struct WorkerSetup {
  std::string config_text;
  std::string source;            ///< the config's file name, for messages
  std::string robot;             ///< the revision the run is on (a config without `robot:`)
  std::string calibration_text;  ///< a dyret-calibration/1 text, or empty
  std::uint64_t seed{1};
};

/// A rank's answer to a setup: ready to evaluate, and how long it took to get there.
struct WorkerReady {
  double loaded_s{0};   ///< process start to MPI_Init called: exec, loading (< 0: unknown)
  double started_s{0};  ///< process start to MPI initialised (< 0: unknown)
  double setup_s{0};    ///< rebuilding the experiment from the setup (robot, simulation)
  std::string error;    ///< why the setup failed, if it did
};

/// One evaluation sent to a rank: its place in rank 0's batch and the request.
struct WorkItem {
  std::uint64_t index{0};
  EvaluationRequest request;
};

/// An evaluation's result from a rank, or why the rank could not make it.
struct WorkResult {
  std::uint64_t index{0};
  bool failed{false};
  std::string error;  ///< when failed
  EvaluationOutcome outcome;
};

std::vector<std::uint8_t> pack(const WorkerSetup& setup);
std::vector<std::uint8_t> pack(const WorkerReady& ready);
std::vector<std::uint8_t> pack(const WorkItem& item);
std::vector<std::uint8_t> pack(const WorkResult& result);

/// @throws Error "<what>: message of N bytes ends inside <field>" (or names the bad field) on a
///         truncated or damaged message; never reads past the bytes.
WorkerSetup unpackSetup(const std::vector<std::uint8_t>& bytes);
WorkerReady unpackReady(const std::vector<std::uint8_t>& bytes);
WorkItem unpackItem(const std::vector<std::uint8_t>& bytes);
WorkResult unpackResult(const std::vector<std::uint8_t>& bytes);

}  // namespace dyret::mpi
