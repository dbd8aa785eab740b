#pragma once

#include <cstdio>
#include <cstdlib>

/// Always-on check of an internal invariant (not of user input: that throws dyret::Error).
/// A failure is a bug in the workbench, so it reports the place and aborts.
#define DYRET_DEMAND(condition)                                                          \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      std::fprintf(stderr, "%s:%d: internal invariant failed: %s\n", __FILE__, __LINE__, \
                   #condition);                                                          \
      std::abort();                                                                      \
    }                                                                                    \
  } while (false)
