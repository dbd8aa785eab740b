#pragma once

#include "engine/evo/run_report.h"
#include "engine/store/run_store.h"

namespace dyret {

/// Reads a run's file into a report.
RunReport buildRunReport(const RunStore& store);

}  // namespace dyret
