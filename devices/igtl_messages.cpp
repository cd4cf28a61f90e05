#include "devices/igtl_messages.h"

#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>
#include <igtlStatusMessage.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>
#include <igtl_image.h>
#include <igtl_tdata.h>
#include <igtl_util.h>

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace uscal {

namespace {

constexpr size_t kExtendedHeaderMinSize = 12;  // OpenIGTLink 3: sizes and a message id
constexpr size_t kTransformContentSize = 48;   // 12 float32

uint16_t BigEndian16(const unsigned char* p) { return static_cast<uint16_t>(p[0] << 8 | p[1]); }
uint32_t BigEndian32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
         static_cast<uint32_t>(p[2]) << 8 | p[3];
}

std::string FixedString(const char* text, size_t size) {
  return std::string(text, std::find(text, text + size, '\0'));
}

// The content of a version 2 body (between the extended header and the metadata), and the
// metadata; false when the sizes do not fit the body.
bool UnwrapVersion2(const std::vector<unsigned char>& body, size_t* offset, size_t* size,
                    std::map<std::string, std::string>* metadata) {
  if (body.size() < kExtendedHeaderMinSize) return false;
  const size_t extended = BigEndian16(&body[0]);
  const size_t meta_header = BigEndian16(&body[2]);
  const size_t meta_body = BigEndian32(&body[4]);
  if (extended < kExtendedHeaderMinSize || extended + meta_header + meta_body > body.size()) {
    return false;
  }
  *offset = extended;
  *size = body.size() - extended - meta_header - meta_body;
  if (meta_header < 2) return meta_header == 0 && meta_body == 0;
  // Metadata header: count, then per entry key size, value encoding, value size; then the
  // keys and values one after the other.
  const unsigned char* header = &body[body.size() - meta_header - meta_body];
  const unsigned char* data = header + meta_header;
  const size_t count = BigEndian16(header);
  if (2 + 8 * count > meta_header) return false;
  size_t used = 0;
  for (size_t i = 0; i < count; ++i) {
    const unsigned char* entry = header + 2 + 8 * i;
    const size_t key_size = BigEndian16(entry);
    const size_t value_size = BigEndian32(entry + 4);
    if (used + key_size + value_size > meta_body) return false;
    const std::string key(reinterpret_cast<const char*>(data + used), key_size);
    const std::string value(reinterpret_cast<const char*>(data + used + key_size), value_size);
    (*metadata)[key] = value;
    used += key_size + value_size;
  }
  return true;
}

// A version 1 header for `content`, for the library's unpacker.
igtl::MessageHeader::Pointer LibraryHeader(const IgtlHeader& header, const unsigned char* content,
                                           size_t size) {
  igtl_header raw{};
  raw.version = 1;
  // Fixed-size fields, NUL-padded but not NUL-terminated when full.
  std::memcpy(raw.name, header.type.data(), std::min<size_t>(header.type.size(), IGTL_HEADER_TYPE_SIZE));
  std::memcpy(raw.device_name, header.device.data(),
              std::min<size_t>(header.device.size(), IGTL_HEADER_NAME_SIZE));
  raw.timestamp = 0;
  raw.body_size = size;
  raw.crc = crc64(const_cast<unsigned char*>(content), size, 0);
  igtl_header_convert_byte_order(&raw);
  igtl::MessageHeader::Pointer library = igtl::MessageHeader::New();
  library->InitPack();
  std::memcpy(library->GetPackPointer(), &raw, IGTL_HEADER_SIZE);
  library->Unpack();
  return library;
}

template <typename Message>
bool UnpackWithLibrary(Message* message, const IgtlHeader& header, const unsigned char* content,
                       size_t size) {
  message->SetMessageHeader(LibraryHeader(header, content, size));
  message->AllocatePack();
  std::memcpy(message->GetPackBodyPointer(), content, size);
  return (message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) != 0;
}

IgtlContent DecodeTransform(const IgtlHeader& header, const unsigned char* content, size_t size,
                            IgtlContent result) {
  if (size != kTransformContentSize) {
    result.problem = "TRANSFORM body of " + std::to_string(size) + " bytes (48 expected)";
    return result;
  }
  igtl::TransformMessage::Pointer message = igtl::TransformMessage::New();
  if (!UnpackWithLibrary(message.GetPointer(), header, content, size)) {
    result.problem = "TRANSFORM could not be unpacked";
    return result;
  }
  igtl::Matrix4x4 m;
  message->GetMatrix(m);
  IgtlTransform transform;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) transform.matrix(r, c) = m[r][c];
  }
  if (!transform.matrix.allFinite()) {
    result.problem = "TRANSFORM holds a non-finite number";
    return result;
  }
  const auto status = result.metadata.find("TransformStatus");
  if (status != result.metadata.end() && status->second != "OK") {
    transform.status = TransformStatus::kInvalid;
  }
  result.value = transform;
  return result;
}

// Unpacked here, not by the library: its element keeps no name of the full 20 characters
// ("StylusTipToReference"), which PLUS sends.
IgtlContent DecodeTrackingData(const unsigned char* content, size_t size, IgtlContent result) {
  if (size % IGTL_TDATA_ELEMENT_SIZE != 0) {
    result.problem =
        "TDATA body of " + std::to_string(size) + " bytes is not a whole number of tools";
    return result;
  }
  constexpr size_t kMatrixOffset = IGTL_TDATA_LEN_NAME + 2;  // after the name, type, reserved
  IgtlTrackingData data;
  for (size_t at = 0; at < size; at += IGTL_TDATA_ELEMENT_SIZE) {
    const unsigned char* element = content + at;
    float values[12];
    for (int i = 0; i < 12; ++i) {
      const uint32_t bits = BigEndian32(element + kMatrixOffset + 4 * i);
      std::memcpy(&values[i], &bits, sizeof(bits));
    }
    // By columns, as in TRANSFORM: the rotation's three columns, then the translation.
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 3; ++r) matrix(r, c) = values[3 * c + r];
    }
    if (!matrix.allFinite()) {
      result.problem = "TDATA holds a non-finite number";
      return result;
    }
    data.tools.emplace_back(
        FixedString(reinterpret_cast<const char*>(element), IGTL_TDATA_LEN_NAME), matrix);
  }
  result.value = std::move(data);
  return result;
}

IgtlContent DecodeImage(const IgtlHeader& header, const unsigned char* content, size_t size,
                        IgtlContent result) {
  if (size < IGTL_IMAGE_HEADER_SIZE) {
    result.problem = "IMAGE body shorter than its 72-byte image header";
    return result;
  }
  // Check what the image header claims against the bytes that came, before the library
  // touches the pixels.
  igtl_image_header image_header;
  std::memcpy(&image_header, content, IGTL_IMAGE_HEADER_SIZE);
  igtl_image_convert_byte_order(&image_header);
  const int components = image_header.num_components;
  if (image_header.scalar_type != IGTL_IMAGE_STYPE_TYPE_UINT8 ||
      (components != 1 && components != 3 && components != 4)) {
    result.problem = "IMAGE with scalar type " + std::to_string(image_header.scalar_type) + " and " +
                     std::to_string(components) +
                     " components: only 8-bit grey, RGB or RGBA images are supported";
    return result;
  }
  const int width = image_header.size[0], height = image_header.size[1];
  if (image_header.size[2] != 1 || width == 0 || height == 0) {
    result.problem = "IMAGE of " + std::to_string(width) + " x " + std::to_string(height) + " x " +
                     std::to_string(image_header.size[2]) + ": a single 2-D B-scan is expected";
    return result;
  }
  for (int i = 0; i < 3; ++i) {
    if (image_header.subvol_size[i] != image_header.size[i] || image_header.subvol_offset[i] != 0) {
      result.problem = "IMAGE sends a sub-volume: only whole images are supported";
      return result;
    }
  }
  const uint64_t pixel_bytes = static_cast<uint64_t>(width) * height * components;
  if (IGTL_IMAGE_HEADER_SIZE + pixel_bytes > size) {
    result.problem = "IMAGE of " + std::to_string(width) + " x " + std::to_string(height) +
                     " needs " + std::to_string(pixel_bytes) + " pixel bytes, the body has " +
                     std::to_string(size - IGTL_IMAGE_HEADER_SIZE);
    return result;
  }
  igtl::ImageMessage::Pointer message = igtl::ImageMessage::New();
  if (!UnpackWithLibrary(message.GetPointer(), header, content, size)) {
    result.problem = "IMAGE could not be unpacked";
    return result;
  }
  const cv::Mat pixels(height, width, CV_8UC(components), message->GetScalarPointer());
  IgtlImage image{GrayImage(width, height)};
  cv::Mat grey = image.image.AsMat();
  if (components == 1) {
    pixels.copyTo(grey);
  } else {
    cv::cvtColor(pixels, grey, components == 3 ? cv::COLOR_RGB2GRAY : cv::COLOR_RGBA2GRAY);
  }
  result.value = image;
  return result;
}

}  // namespace

IgtlHeader ParseIgtlHeader(const unsigned char* bytes) {
  igtl_header raw;
  std::memcpy(&raw, bytes, IGTL_HEADER_SIZE);
  igtl_header_convert_byte_order(&raw);
  IgtlHeader header;
  header.version = raw.version;
  header.type = FixedString(raw.name, IGTL_HEADER_TYPE_SIZE);
  header.device = FixedString(raw.device_name, IGTL_HEADER_NAME_SIZE);
  // Upper 32 bits: seconds; lower 32: fraction of a second in units of 2^-32.
  const uint32_t seconds = static_cast<uint32_t>(raw.timestamp >> 32);
  const uint32_t fraction = static_cast<uint32_t>(raw.timestamp & 0xffffffffu);
  header.timestamp = seconds + igtl_frac_to_nanosec(fraction) * 1e-9;
  header.body_size = raw.body_size;
  header.crc = raw.crc;
  return header;
}

IgtlContent DecodeIgtlMessage(const IgtlHeader& header, const std::vector<unsigned char>& body) {
  IgtlContent result;
  result.device = header.device;
  if (header.type != "TRANSFORM" && header.type != "IMAGE" && header.type != "TDATA") return result;
  size_t offset = 0, size = body.size();
  if (header.version >= 2 && !UnwrapVersion2(body, &offset, &size, &result.metadata)) {
    result.problem = header.type + " has an extended header or metadata that does not fit its body";
    return result;
  }
  const auto long_name = result.metadata.find("IGTL_DEVICE_NAME");
  if (long_name != result.metadata.end() && !long_name->second.empty()) {
    result.device = long_name->second;
  }
  const unsigned char* content = body.data() + offset;
  if (header.type == "TRANSFORM") return DecodeTransform(header, content, size, std::move(result));
  if (header.type == "TDATA") return DecodeTrackingData(content, size, std::move(result));
  return DecodeImage(header, content, size, std::move(result));
}

std::vector<unsigned char> EncodeIgtlTransform(const std::string& device,
                                               const Eigen::Matrix4d& matrix, double timestamp) {
  igtl::TransformMessage::Pointer message = igtl::TransformMessage::New();
  message->SetDeviceName(device.c_str());
  igtl::Matrix4x4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m[r][c] = static_cast<float>(matrix(r, c));
  }
  message->SetMatrix(m);
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  stamp->SetTime(timestamp);
  message->SetTimeStamp(stamp);
  message->Pack();
  const auto* bytes = static_cast<const unsigned char*>(message->GetPackPointer());
  return std::vector<unsigned char>(bytes, bytes + message->GetPackSize());
}

std::vector<unsigned char> EncodeIgtlHello() {
  igtl::StatusMessage::Pointer status = igtl::StatusMessage::New();
  status->SetDeviceName("uscal");
  status->SetCode(igtl::StatusMessage::STATUS_OK);
  status->SetSubCode(0);
  status->SetErrorName("");
  status->SetStatusString("uscal acquisition client");
  status->Pack();
  const auto* bytes = static_cast<const unsigned char*>(status->GetPackPointer());
  return std::vector<unsigned char>(bytes, bytes + status->GetPackSize());
}

}  // namespace uscal
