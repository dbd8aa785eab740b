#pragma once

#include <cstdint>
#include <vector>

#include "engine/hw/operator.h"
#include "engine/store/run_store.h"

namespace dyret::hw {

/// After a robot run was resumed: records as interrupted every attempt a stop or kill cut short
/// (an attempt of an individual still to evaluate) and tells the operator which individual was in
/// flight; it is evaluated again after the reset. Returns those individuals.
std::vector<std::int64_t> recordInterruptedAttempts(RunStore& store,
                                                    const std::vector<std::int64_t>& in_flight,
                                                    Operator& op);

}  // namespace dyret::hw
