// libFuzzer target: the OpenIGTLink stream as the recorder reads it (devices/igtl_framer.h,
// then devices/igtl_messages.h), bytes arriving in chunks whose sizes the input chooses.
// Beyond "no crash, no sanitizer report": every message the framer returns passes the header
// check, has the body its header declares and is made of the input's bytes, and the framer
// never holds more than it was given.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "devices/igtl_framer.h"
#include "devices/igtl_messages.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  constexpr uint64_t kLimit = 1 << 20;
  uscal::IgtlFramer framer(kLimit);
  const size_t chunk = 1 + data[0] % 97;  // from byte-by-byte to whole messages at once
  size_t framed_bytes = 0, given = 0;
  for (size_t at = 1; at < size; at += chunk) {
    const size_t n = std::min(chunk, size - at);
    framer.Append(data + at, n);
    given += n;
    while (auto event = framer.Next()) {
      const auto* message = std::get_if<uscal::IgtlFramedMessage>(&*event);
      if (message == nullptr) continue;
      USCAL_FUZZ_CHECK(message->body.size() == message->header.body_size);
      bool need_more = false;
      USCAL_FUZZ_CHECK(uscal::CheckIgtlHeader(message->header, message->body.data(),
                                              message->body.size(), kLimit, &need_more)
                           .empty());
      USCAL_FUZZ_CHECK(!need_more);
      framed_bytes += uscal::kIgtlHeaderSize + message->body.size();
      const uscal::IgtlContent content = uscal::DecodeIgtlMessage(message->header, message->body);
      if (const auto* image = std::get_if<uscal::IgtlImage>(&content.value)) {
        USCAL_FUZZ_CHECK(image->image.size_bytes() <= message->body.size());
      }
    }
    USCAL_FUZZ_CHECK(framed_bytes + framer.pending_bytes() <= given);
  }
  return 0;
}
