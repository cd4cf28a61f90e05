// libFuzzer target: the IGSTK precomputed_transform XML reader (formats.md 1.2). What it reads
// is written back and read again: the numbers agree to the file's 10 decimals.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/igstk_xml.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::PrecomputedTransform transform;
  try {
    transform = uscal::ParsePrecomputedTransformXml(text, "fuzz.xml");
  } catch (const uscal::InputError&) {
    return 0;
  }
  std::string written;
  try {
    written = uscal::PrecomputedTransformXmlText(transform, "fuzz.xml");
  } catch (const uscal::InputError&) {
    return 0;
  }
  const uscal::PrecomputedTransform again = uscal::ParsePrecomputedTransformXml(written, "fuzz.xml");
  USCAL_FUZZ_CHECK(again.kind == transform.kind);
  const double scale = 1 + transform.affine.cwiseAbs().maxCoeff();
  USCAL_FUZZ_CHECK((again.affine - transform.affine).cwiseAbs().maxCoeff() <= 1e-9 * scale);
  return 0;
}
