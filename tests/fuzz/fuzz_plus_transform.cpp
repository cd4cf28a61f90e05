// libFuzzer target: the PLUS <Transform> calibration XML reader (formats.md 1.3), with its
// plausibility checks (a 0 0 0 1 bottom row, a translation within 10 m, a regular 3x3 block)
// and a round-trip check.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/plus_transform.h"
#include "core/io/value_checks.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::PlusTransformElement transform;
  try {
    transform = uscal::ParsePlusTransformXml(text, "fuzz.xml", "Image", "Probe");
  } catch (const uscal::InputError&) {
    return 0;
  }
  USCAL_FUZZ_CHECK(uscal::AffineProblem(transform.matrix).empty());
  std::string written;
  try {
    written = uscal::PlusTransformXmlText(transform, "fuzz.xml");
  } catch (const uscal::InputError&) {
    return 0;
  }
  const uscal::PlusTransformElement back =
      uscal::ParsePlusTransformXml(written, "fuzz.xml", "Image", "Probe");
  USCAL_FUZZ_CHECK(back.matrix == transform.matrix);
  return 0;
}
