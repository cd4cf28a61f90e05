// libFuzzer target: the lines CSV reader (formats.md 2.2), with a round-trip check.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/lines_csv.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::LineRecords lines;
  try {
    lines = uscal::ParseLinesCsv(text, "fuzz.csv");
  } catch (const uscal::InputError&) {
    return 0;
  }
  std::string written;
  try {
    written = uscal::LinesCsvText(lines, "fuzz.csv");
  } catch (const uscal::InputError&) {
    return 0;
  }
  USCAL_FUZZ_CHECK(uscal::LinesCsvText(uscal::ParseLinesCsv(written, "fuzz.csv"), "fuzz.csv") == written);
  return 0;
}
