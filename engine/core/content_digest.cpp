#include "engine/core/content_digest.h"

#include <cstdint>
#include <cstdio>

namespace dyret {

std::string contentDigest(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // the FNV-1a offset basis and prime, 64 bits
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace dyret
