#pragma once

#include <cstdint>
#include <string>

#include "engine/io/gait_file.h"
#include "engine/store/run_store.h"

namespace dyret {

/// An individual of a DyRET run as a gait file the robot's software loads: its decoded gait and
/// leg lengths on the run's robot, with provenance (the run, the individual, its generation and
/// objectives, the run's date, `tool`).
/// @throws ConfigError naming `run_path` for a test-problem run or an individual it does not have
GaitFile exportIndividual(const RunStore& store, const std::string& run_path,
                          std::int64_t individual_id, const std::string& tool);

/// "RUN-individual-ID.yaml": the default file name for an exported individual.
std::string exportFileName(const std::string& run_path, std::int64_t individual_id);

}  // namespace dyret
