#pragma once
// Cuts an OpenIGTLink byte stream into messages without trusting it. Each header is checked
// before its body size is believed: the header version, the type against the protocol's
// types, a body size sane for that type, and for IMAGE the image header too (the body must
// be exactly the image header plus its pixels, plus the version 2 extended header and
// metadata). A header that fails, or a body whose CRC fails, is not consumed: the framer
// resynchronises on the next valid header, one byte further on, so one corrupt message costs
// that message only (a body declared 10 bytes short would otherwise swallow the stream).
// No socket here: bytes go in with Append(), messages and skips come out of Next(), so the
// same code is fuzzed (tests/fuzz/fuzz_igtl_stream.cpp) and tested byte by byte.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "devices/igtl_messages.h"

namespace uscal {

struct IgtlFramedMessage {
  IgtlHeader header;
  std::vector<unsigned char> body;  // body_size bytes, CRC checked
};

// Why bytes were skipped: one event per message whose CRC failed, and one per run of bytes
// that are no valid header, however many it takes to find the next one.
enum class IgtlSkipReason { kBadHeader, kCrcFailure };
const char* IgtlSkipReasonName(IgtlSkipReason reason);  // "bad header", "CRC failure"

struct IgtlSkip {
  IgtlSkipReason reason = IgtlSkipReason::kBadHeader;
  std::string detail;  // what was wrong, peer strings escaped
};

using IgtlFramerEvent = std::variant<IgtlFramedMessage, IgtlSkip>;

// Whether `header` (and, for IMAGE, the `available` bytes of body that follow it) can be a
// real message: "" when it can, else why not. `need_more` is set when the check needs more
// of the body than is available (the image header).
std::string CheckIgtlHeader(const IgtlHeader& header, const unsigned char* body, size_t available,
                            uint64_t max_message_bytes, bool* need_more);

class IgtlFramer {
 public:
  explicit IgtlFramer(uint64_t max_message_bytes) : max_message_bytes_(max_message_bytes) {}

  void Append(const unsigned char* data, size_t size);
  // The next message or skip, or nullopt when more bytes are needed.
  std::optional<IgtlFramerEvent> Next();
  // Bytes received and not yet returned: part of a message, or being scanned.
  size_t pending_bytes() const { return buffer_.size() - start_; }
  // The message being waited for is taken for corrupt (its declared body never came, the
  // peer went quiet): the framer resynchronises inside what did come, which may hold whole
  // messages. The skip, or nullopt when already resynchronising or nothing is pending.
  std::optional<IgtlSkip> AbandonPending();

 private:
  const uint64_t max_message_bytes_;
  std::vector<unsigned char> buffer_;
  size_t start_ = 0;        // the first byte not consumed
  bool resyncing_ = false;  // a skip was reported; looking for the next valid header
};

}  // namespace uscal
