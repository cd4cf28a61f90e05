#pragma once
// OpenIGTLink messages as uscal reads and writes them (openigtlink.org protocol; Debian's
// libopenigtlink 1.11 does the packing): the 58-byte header, then IMAGE, TRANSFORM and TDATA
// bodies. The library only knows header version 1; peers built on OpenIGTLink 3 (PLUS
// Server, 3D Slicer) may send version 2 bodies (an extended header before the content and
// metadata after it), which are unwrapped here so both versions decode. Bodies come from
// devices/igtl_framer.h, which checked the header and the CRC; the content is checked here
// against what it claims before use.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "core/data/gray_image.h"
#include "core/data/tracked_frame.h"

namespace uscal {

inline constexpr size_t kIgtlHeaderSize = 58;

struct IgtlHeader {
  int version = 1;        // header version: 1, or 2 (extended header and metadata)
  std::string type;       // "IMAGE", "TRANSFORM", ...
  std::string device;     // the device name: "ProbeToTracker", "Image_Reference", ...
  double timestamp = 0;   // seconds in the sender's clock; 0 when the sender sets none
  uint64_t body_size = 0;
  uint64_t crc = 0;
};

IgtlHeader ParseIgtlHeader(const unsigned char* bytes);  // kIgtlHeaderSize bytes

struct IgtlTransform {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // mm
  // PLUS marks a pose it could not measure with metadata TransformStatus = INVALID.
  TransformStatus status = TransformStatus::kOk;
};

struct IgtlImage {
  GrayImage image;  // 8-bit grey (RGB and RGBA are converted)
};

// TDATA: several tools in one message, as PLUS's tracker servers send them. Each element's
// name is the tool's transform name ("ProbeToReference", cut to 20 characters); a tool of
// the stream missing from a message is out of view.
struct IgtlTrackingData {
  std::vector<std::pair<std::string, Eigen::Matrix4d>> tools;
};

// The decoded content of one message. `problem` is set (and `value` empty) when the message
// is malformed or of a kind uscal cannot use (16-bit pixels, a 3-D volume): it is skipped.
// A message of another type (STATUS, STRING, ...) decodes to an empty value without problem.
struct IgtlContent {
  std::variant<std::monostate, IgtlTransform, IgtlImage, IgtlTrackingData> value;
  std::string problem;
  std::map<std::string, std::string> metadata;  // header version 2 only
  // The sender's name of the device: metadata IGTL_DEVICE_NAME when present (OpenIGTLink 3
  // peers put a name longer than the header's 20 characters there), else the header's.
  std::string device;
};

// `body` is a framed message's (devices/igtl_framer.h: header checked, CRC verified).
IgtlContent DecodeIgtlMessage(const IgtlHeader& header, const std::vector<unsigned char>& body);

// A TRANSFORM in header version 1, as every OpenIGTLink peer reads it; `timestamp` in
// seconds (0: none).
std::vector<unsigned char> EncodeIgtlTransform(const std::string& device,
                                               const Eigen::Matrix4d& matrix, double timestamp);

// The client's greeting, a STATUS message in header version 1. A peer on OpenIGTLink 3
// answers each client in the version the client speaks, so this keeps the session in
// version 1 (Slicer's own connector greets the same way, with version 2).
std::vector<unsigned char> EncodeIgtlHello();

}  // namespace uscal
