#pragma once

#include <cstddef>

namespace dyret {

/// Resident set size of this process (bytes), from /proc/self/statm; 0 where unavailable.
std::size_t residentMemoryBytes();

}  // namespace dyret
