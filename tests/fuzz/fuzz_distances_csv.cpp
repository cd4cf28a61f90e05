// libFuzzer target: the known distances CSV reader (uscal evaluate accuracy --distances):
// every distance it returns is positive and within 10 m, or it throws InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/evaluation/distances_csv.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const uscal::KnownDistance& distance : uscal::ParseDistancesCsv(text, "fuzz.csv")) {
      USCAL_FUZZ_CHECK(distance.distance_mm > 0 && distance.distance_mm <= 1e4);
    }
  } catch (const uscal::InputError&) {
  }
  return 0;
}
