#include "tests/devices/igtl_test_server.h"

#include <arpa/inet.h>
#include <igtlImageMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtl_header.h>
#include <igtl_util.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstring>

#include "devices/igtl_messages.h"

namespace uscal::testing {

IgtlTestServer::IgtlTestServer() {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  ::listen(listen_fd_, 4);
  socklen_t length = sizeof(address);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

IgtlTestServer::~IgtlTestServer() {
  CloseClient();
  CloseListener();
}

bool IgtlTestServer::Accept(double timeout_s) {
  CloseClient();
  pollfd p{listen_fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return false;
  client_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  return client_fd_ >= 0;
}

bool IgtlTestServer::Send(const Bytes& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(client_fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

Bytes IgtlTestServer::Received(double timeout_s, size_t size) {
  Bytes bytes;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  unsigned char buffer[4096];
  while (std::chrono::steady_clock::now() < deadline && (size == 0 || bytes.size() < size)) {
    pollfd p{client_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const ssize_t n = ::recv(client_fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  return bytes;
}

void IgtlTestServer::CloseClient() {
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = -1;
}

void IgtlTestServer::CloseListener() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

namespace {
template <typename Message>
Bytes Packed(Message* message) {
  message->Pack();
  const auto* bytes = static_cast<const unsigned char*>(message->GetPackPointer());
  return Bytes(bytes, bytes + message->GetPackSize());
}

void SetTime(igtl::MessageBase* message, double timestamp) {
  igtl::TimeStamp::Pointer ts = igtl::TimeStamp::New();
  ts->SetTime(timestamp);
  message->SetTimeStamp(ts);
}

void PutBigEndian(Bytes* out, uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<unsigned char>(value >> (8 * i)));
}
}  // namespace

Bytes PackTransform(const std::string& device, const Eigen::Matrix4d& matrix, double timestamp) {
  return EncodeIgtlTransform(device, matrix, timestamp);  // the library packs it (pyigtl checks)
}

Bytes PackTrackingData(const std::string& device,
                       const std::vector<std::pair<std::string, Eigen::Matrix4d>>& tools,
                       double timestamp) {
  igtl::TrackingDataMessage::Pointer message = igtl::TrackingDataMessage::New();
  message->SetDeviceName(device.c_str());
  for (const auto& [name, matrix] : tools) {
    igtl::TrackingDataElement::Pointer element = igtl::TrackingDataElement::New();
    element->SetName(name.c_str());
    element->SetType(igtl::TrackingDataElement::TYPE_6D);
    igtl::Matrix4x4 m;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m[r][c] = static_cast<float>(matrix(r, c));
    }
    element->SetMatrix(m);
    message->AddTrackingDataElement(element);
  }
  SetTime(message.GetPointer(), timestamp);
  return Packed(message.GetPointer());
}

Bytes PackImage(const std::string& device, const GrayImage& image, double timestamp, int components,
                int scalar_type) {
  igtl::ImageMessage::Pointer message = igtl::ImageMessage::New();
  message->SetDeviceName(device.c_str());
  message->SetDimensions(image.width(), image.height(), 1);
  message->SetSpacing(0.1f, 0.1f, 1.0f);
  message->SetScalarType(scalar_type);
  message->SetNumComponents(components);
  message->AllocateScalars();
  auto* pixels = static_cast<unsigned char*>(message->GetScalarPointer());
  const size_t scalar_bytes = igtl_get_scalar_size(scalar_type);
  for (size_t i = 0; i < image.size_bytes(); ++i) {
    for (size_t c = 0; c < static_cast<size_t>(components) * scalar_bytes; ++c) {
      pixels[i * components * scalar_bytes + c] = image.data()[i];
    }
  }
  SetTime(message.GetPointer(), timestamp);
  return Packed(message.GetPointer());
}

Bytes ToVersion2(const Bytes& version1, const std::map<std::string, std::string>& metadata) {
  const Bytes content(version1.begin() + IGTL_HEADER_SIZE, version1.end());
  Bytes meta_header, meta_body;
  PutBigEndian(&meta_header, metadata.size(), 2);
  for (const auto& [key, value] : metadata) {
    PutBigEndian(&meta_header, key.size(), 2);
    PutBigEndian(&meta_header, 3, 2);  // US-ASCII (IANA MIBenum 3)
    PutBigEndian(&meta_header, value.size(), 4);
    meta_body.insert(meta_body.end(), key.begin(), key.end());
    meta_body.insert(meta_body.end(), value.begin(), value.end());
  }
  Bytes body;
  PutBigEndian(&body, 12, 2);
  PutBigEndian(&body, meta_header.size(), 2);
  PutBigEndian(&body, meta_body.size(), 4);
  PutBigEndian(&body, 7, 4);  // message id
  body.insert(body.end(), content.begin(), content.end());
  body.insert(body.end(), meta_header.begin(), meta_header.end());
  body.insert(body.end(), meta_body.begin(), meta_body.end());

  igtl_header header;
  std::memcpy(&header, version1.data(), IGTL_HEADER_SIZE);
  igtl_header_convert_byte_order(&header);
  header.version = 2;
  header.body_size = body.size();
  header.crc = crc64(body.data(), body.size(), 0);
  igtl_header_convert_byte_order(&header);
  Bytes message(IGTL_HEADER_SIZE + body.size());
  std::memcpy(message.data(), &header, IGTL_HEADER_SIZE);
  std::copy(body.begin(), body.end(), message.begin() + IGTL_HEADER_SIZE);
  return message;
}

GrayImage PatternImage(int width, int height, int seed) {
  GrayImage image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.mutable_data()[static_cast<size_t>(y) * width + x] =
          static_cast<uint8_t>((x * 7 + y * 13 + seed * 31) % 256);
    }
  }
  return image;
}

Eigen::Matrix4d PatternPose(int index) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.05 * index, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.topRightCorner<3, 1>() = Eigen::Vector3d(10 + index, -20 + 0.5 * index, 300 - 2 * index);
  return pose;
}

}  // namespace uscal::testing
