// libFuzzer target: the phantom definition JSON reader (formats.md 2.3), with a round trip.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/phantom_json.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uscal::PhantomDefinition phantom;
  try {
    phantom = uscal::ParsePhantomDefinition(text, "fuzz.json");
  } catch (const uscal::InputError&) {
    return 0;
  }
  std::string written;
  try {
    written = uscal::PhantomDefinitionText(phantom, "fuzz.json");
  } catch (const uscal::InputError&) {
    return 0;
  }
  USCAL_FUZZ_CHECK(uscal::PhantomDefinitionText(uscal::ParsePhantomDefinition(written, "fuzz.json"),
                                                "fuzz.json") == written);
  return 0;
}
