#pragma once
// What the fuzz targets assert beyond "no crash, no sanitizer report": a reader either
// returns or throws InputError (anything else escapes and libFuzzer reports it), and what
// it returned survives a write and a second read unchanged.
#include <cstdio>
#include <cstdlib>

// Aborts (a finding for libFuzzer) with a message when `condition` does not hold.
#define USCAL_FUZZ_CHECK(condition)                                                  \
  do {                                                                               \
    if (!(condition)) {                                                              \
      std::fprintf(stderr, "fuzz check failed: %s (%s:%d)\n", #condition, __FILE__,  \
                   __LINE__);                                                        \
      std::abort();                                                                  \
    }                                                                                \
  } while (0)
