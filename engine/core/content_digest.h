#pragma once

#include <string>
#include <string_view>

namespace dyret {

/// A 64-bit FNV-1a digest of some bytes as 16 hex digits: tells whether a file's content changed
/// (a run's robot since the run started), not a cryptographic hash.
std::string contentDigest(std::string_view bytes);

}  // namespace dyret
