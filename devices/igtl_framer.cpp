#include "devices/igtl_framer.h"

#include <igtl_image.h>
#include <igtl_util.h>

#include <algorithm>
#include <cstring>

#include "core/util/printable.h"

namespace uscal {

namespace {

constexpr size_t kExtendedHeaderSize = 12;         // OpenIGTLink 3: sizes and a message id
constexpr uint64_t kSmallMessageLimit = 1u << 20;  // what a non-bulk message may hold

// The protocol's message types (openigtlink.org, version 3); each may also be queried and
// answered with a GET_, STT_, STP_ or RTS_ prefix, cut to the 12 characters of the field.
struct TypeRule {
  const char* name;
  uint64_t min_content;
  uint64_t element;  // the content is a whole number of these (0: any size)
  bool bulk;         // may exceed kSmallMessageLimit (pixels, arrays, meshes)
};
constexpr TypeRule kTypes[] = {
    {"TRANSFORM", 48, 48, false}, {"IMAGE", IGTL_IMAGE_HEADER_SIZE, 0, true},
    {"POSITION", 12, 0, false},   {"STATUS", 30, 0, false},
    {"CAPABILITY", 0, 12, false}, {"IMGMETA", 0, 260, false},
    {"LBMETA", 0, 116, false},    {"COLORT", 2, 0, true},
    {"POINT", 0, 136, false},     {"TRAJ", 0, 150, false},
    {"TDATA", 0, 70, false},      {"QTDATA", 0, 50, false},
    {"SENSOR", 10, 0, false},     {"STRING", 4, 0, false},
    {"NDARRAY", 2, 0, true},      {"BIND", 2, 0, true},
    {"POLYDATA", 0, 0, true},     {"QTRANS", 28, 0, false},
    {"COMMAND", 138, 0, false},   {"RTS_COMMAND", 138, 0, false},
    {"VIDEO", 0, 0, true},        {"VIDEOMETA", 0, 0, false},
};

uint16_t BigEndian16(const unsigned char* p) { return static_cast<uint16_t>(p[0] << 8 | p[1]); }
uint32_t BigEndian32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
         static_cast<uint32_t>(p[2]) << 8 | p[3];
}

// The rule of a type name; nullptr when it is none of the protocol's. `query` is set for
// the GET_/STT_/STP_/RTS_ forms, whose bodies are small and not checked further.
const TypeRule* FindType(const std::string& type, bool* query) {
  *query = false;
  for (const TypeRule& rule : kTypes) {
    if (type == rule.name) return &rule;
  }
  for (const char* prefix : {"GET_", "STT_", "STP_", "RTS_"}) {
    if (type.rfind(prefix, 0) != 0) continue;
    const std::string base = type.substr(4);
    for (const TypeRule& rule : kTypes) {
      const std::string name = rule.name;
      // A full 12-character field may hold a cut name ("RTS_CAPABIL").
      if (name == base || (type.size() == 12 && name.rfind(base, 0) == 0)) {
        *query = true;
        return &rule;
      }
    }
  }
  return nullptr;
}

bool IsTypeName(const std::string& type) {
  return !type.empty() && std::all_of(type.begin(), type.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

uint64_t ScalarBytes(int scalar_type) {
  switch (scalar_type) {
    case IGTL_IMAGE_STYPE_TYPE_INT8:
    case IGTL_IMAGE_STYPE_TYPE_UINT8:
      return 1;
    case IGTL_IMAGE_STYPE_TYPE_INT16:
    case IGTL_IMAGE_STYPE_TYPE_UINT16:
      return 2;
    case IGTL_IMAGE_STYPE_TYPE_INT32:
    case IGTL_IMAGE_STYPE_TYPE_UINT32:
    case IGTL_IMAGE_STYPE_TYPE_FLOAT32:
      return 4;
    case IGTL_IMAGE_STYPE_TYPE_FLOAT64:
      return 8;
    default:
      return 0;
  }
}

// The content an IMAGE's image header promises: its 72 bytes plus its pixels (0 when the
// header names no scalar type).
uint64_t ImageContentSize(const unsigned char* image_header_bytes) {
  igtl_image_header image_header;
  std::memcpy(&image_header, image_header_bytes, IGTL_IMAGE_HEADER_SIZE);
  igtl_image_convert_byte_order(&image_header);
  const uint64_t scalar = ScalarBytes(image_header.scalar_type);
  if (scalar == 0) return 0;
  return IGTL_IMAGE_HEADER_SIZE + uint64_t{image_header.size[0]} * image_header.size[1] *
                                      image_header.size[2] * image_header.num_components * scalar;
}

std::string Size(uint64_t bytes) { return std::to_string(bytes) + " bytes"; }

}  // namespace

const char* IgtlSkipReasonName(IgtlSkipReason reason) {
  return reason == IgtlSkipReason::kBadHeader ? "bad header" : "CRC failure";
}

std::string CheckIgtlHeader(const IgtlHeader& header, const unsigned char* body, size_t available,
                            uint64_t max_message_bytes, bool* need_more) {
  *need_more = false;
  const std::string type = EscapeUnprintable(header.type);
  if (header.version < 1 || header.version > 3) {
    return "header version " + std::to_string(header.version) + " (1 to 3 exist)";
  }
  bool query = false;
  const TypeRule* rule = IsTypeName(header.type) ? FindType(header.type, &query) : nullptr;
  if (rule == nullptr) return "unknown message type '" + type + "'";
  const uint64_t limit =
      rule->bulk && !query ? max_message_bytes : std::min(max_message_bytes, kSmallMessageLimit);
  if (header.body_size > limit) {
    return type + " declares a body of " + Size(header.body_size) + ", over the " + Size(limit) +
           " such a message may hold";
  }
  if (query) return "";
  // The content, between the version 2 extended header and the metadata.
  uint64_t offset = 0, content = header.body_size;
  if (header.version >= 2) {
    if (header.body_size < kExtendedHeaderSize)
      return type + " body shorter than its extended header";
    if (available < kExtendedHeaderSize) {
      *need_more = true;
      return "";
    }
    const uint64_t extended = BigEndian16(body);
    const uint64_t metadata = uint64_t{BigEndian16(body + 2)} + BigEndian32(body + 4);
    if (extended < kExtendedHeaderSize || extended + metadata > header.body_size) {
      return type + " extended header and metadata (" + Size(extended + metadata) +
             ") do not fit its body of " + Size(header.body_size);
    }
    offset = extended;
    content = header.body_size - extended - metadata;
  }
  if (content < rule->min_content || (rule->element > 0 && content % rule->element != 0)) {
    return type + " content of " + Size(content) + " is not a size such a message has";
  }
  if (std::string(rule->name) != "IMAGE") return "";
  if (available < offset + IGTL_IMAGE_HEADER_SIZE) {
    *need_more = true;
    return "";
  }
  const uint64_t expected = ImageContentSize(body + offset);
  if (expected != content) {
    return "IMAGE declares " + Size(content) + " of content, its image header " +
           (expected == 0 ? std::string("names no pixel type") : "needs " + Size(expected));
  }
  return "";
}

void IgtlFramer::Append(const unsigned char* data, size_t size) {
  // Drop what is consumed once it is most of the buffer, so copying stays linear.
  if (start_ > 0 && start_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

std::optional<IgtlSkip> IgtlFramer::AbandonPending() {
  if (pending_bytes() == 0) return std::nullopt;
  std::optional<IgtlSkip> skip;
  if (!resyncing_) {
    std::string what = "a message";
    if (pending_bytes() >= kIgtlHeaderSize) {
      const IgtlHeader header = ParseIgtlHeader(buffer_.data() + start_);
      what = EscapeUnprintable(header.type) + " " + EscapeUnprintable(header.device) +
             " declaring " + Size(header.body_size);
    }
    skip = IgtlSkip{IgtlSkipReason::kBadHeader,
                    what + " never completed (" + Size(pending_bytes()) + " came)"};
  }
  resyncing_ = true;
  ++start_;
  return skip;
}

std::optional<IgtlFramerEvent> IgtlFramer::Next() {
  while (true) {
    if (resyncing_) {
      // A header starts with version 1-3 (big-endian) and an upper-case type letter.
      while (buffer_.size() - start_ >= 3) {
        const unsigned char* p = buffer_.data() + start_;
        if (p[0] == 0 && p[1] >= 1 && p[1] <= 3 && p[2] >= 'A' && p[2] <= 'Z') break;
        ++start_;
      }
    }
    const size_t available = buffer_.size() - start_;
    if (available < kIgtlHeaderSize) return std::nullopt;
    const unsigned char* bytes = buffer_.data() + start_;
    const IgtlHeader header = ParseIgtlHeader(bytes);
    bool need_more = false;
    const std::string problem =
        CheckIgtlHeader(header, bytes + kIgtlHeaderSize, available - kIgtlHeaderSize,
                        max_message_bytes_, &need_more);
    if (need_more) return std::nullopt;
    std::optional<IgtlSkip> skip;
    if (problem.empty()) {
      if (available - kIgtlHeaderSize < header.body_size) return std::nullopt;
      const unsigned char* body = bytes + kIgtlHeaderSize;
      const auto size = static_cast<size_t>(header.body_size);
      if (crc64(const_cast<unsigned char*>(body), size, 0) == header.crc) {
        IgtlFramedMessage message{header, std::vector<unsigned char>(body, body + size)};
        start_ += kIgtlHeaderSize + size;
        resyncing_ = false;
        return message;
      }
      skip = IgtlSkip{IgtlSkipReason::kCrcFailure, EscapeUnprintable(header.type) + " " +
                                                       EscapeUnprintable(header.device) +
                                                       " failed its CRC check"};
    } else {
      skip = IgtlSkip{IgtlSkipReason::kBadHeader, problem};
    }
    // Not consumed: the next valid header may start inside what this one claimed. A header
    // that passed every check is a message lost, counted even while resynchronising (one
    // corrupt message after another); bytes that are no header are one skip in all.
    ++start_;
    const bool counted = !resyncing_ || skip->reason == IgtlSkipReason::kCrcFailure;
    resyncing_ = true;
    if (counted) return *skip;
  }
}

}  // namespace uscal
