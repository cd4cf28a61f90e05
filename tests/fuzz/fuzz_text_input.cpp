// libFuzzer target: the text clean-up every text reader applies (core/util/input_file.h): a
// BOM dropped, binary bytes refused with a line, anything else turned into valid UTF-8 (read as
// Latin-1), so that no reader and no JSON writer ever sees invalid UTF-8.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/util/errors.h"
#include "core/util/input_file.h"
#include "core/util/log.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    uscal::SetLogSink(nullptr);  // the Latin-1 warning, once per input, is not a finding
    return true;
  }();
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string clean;
  try {
    clean = uscal::CleanInputText(text, "fuzz.txt");
  } catch (const uscal::InputError&) {
    // Refused only for binary bytes: a C0 control other than tab, line and page breaks, or DEL.
    const bool binary = std::any_of(text.begin(), text.end(), [](char c) {
      const auto byte = static_cast<unsigned char>(c);
      return (byte < 0x20 && (byte < '\t' || byte > '\r')) || byte == 0x7F;
    });
    USCAL_FUZZ_CHECK(binary);
    return 0;
  }
  USCAL_FUZZ_CHECK(uscal::FirstInvalidUtf8(clean) == std::string::npos);
  USCAL_FUZZ_CHECK(clean.rfind("\xEF\xBB\xBF", 0) != 0 ||
                   text.rfind("\xEF\xBB\xBF\xEF\xBB\xBF", 0) == 0);
  // Valid UTF-8 without a BOM comes back as it went in.
  if (uscal::FirstInvalidUtf8(text) == std::string::npos && text.rfind("\xEF\xBB\xBF", 0) != 0) {
    USCAL_FUZZ_CHECK(clean == text);
  }
  return 0;
}
