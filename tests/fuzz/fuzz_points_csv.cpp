// libFuzzer target: the tracked points CSV reader (formats.md 2.1), with a round-trip check.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/points_csv.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

bool Same(const uscal::TrackedPoints& a, const uscal::TrackedPoints& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].frame != b[i].frame || a[i].label != b[i].label || a[i].u != b[i].u ||
        a[i].v != b[i].v || a[i].tracker_from_probe != b[i].tracker_from_probe ||
        a[i].tracker_from_phantom.has_value() != b[i].tracker_from_phantom.has_value() ||
        a[i].tip_in_tracker.has_value() != b[i].tip_in_tracker.has_value() ||
        (a[i].tracker_from_phantom && *a[i].tracker_from_phantom != *b[i].tracker_from_phantom) ||
        (a[i].tip_in_tracker && *a[i].tip_in_tracker != *b[i].tip_in_tracker)) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::TrackedPoints points;
  try {
    points = uscal::ParsePointsCsv(text, "fuzz.csv");
  } catch (const uscal::InputError&) {
    return 0;
  }
  std::string written;
  try {
    written = uscal::PointsCsvText(points, "fuzz.csv");
  } catch (const uscal::InputError&) {
    return 0;  // e.g. a label with a carriage return: refused on writing, with a message
  }
  USCAL_FUZZ_CHECK(Same(points, uscal::ParsePointsCsv(written, "fuzz.csv")));
  return 0;
}
