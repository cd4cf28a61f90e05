#pragma once
// A peer for the OpenIGTLink tests, written with the same library as the client: messages
// are packed by libopenigtlink (igtl::ImageMessage, igtl::TransformMessage), served from a
// socket bound to 127.0.0.1 only (an ephemeral port), one client at a time. Every wait is
// bounded, so a test that goes wrong fails instead of hanging.
#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/data/gray_image.h"

namespace uscal::testing {

using Bytes = std::vector<unsigned char>;

class IgtlTestServer {
 public:
  IgtlTestServer();  // listening; port() is known at once
  ~IgtlTestServer();
  IgtlTestServer(const IgtlTestServer&) = delete;
  IgtlTestServer& operator=(const IgtlTestServer&) = delete;

  int port() const { return port_; }
  bool Accept(double timeout_s);  // true when a client connected
  bool Send(const Bytes& bytes);
  // What the client sent, gathered for up to timeout_s (until `size` bytes if given).
  Bytes Received(double timeout_s, size_t size = 0);
  void CloseClient();
  void CloseListener();  // the port then refuses connections

 private:
  int listen_fd_ = -1;
  int client_fd_ = -1;
  int port_ = 0;
};

Bytes PackTransform(const std::string& device, const Eigen::Matrix4d& matrix, double timestamp);
// TDATA as PLUS sends a tool list: one element per tool, named by its transform name.
Bytes PackTrackingData(const std::string& device,
                       const std::vector<std::pair<std::string, Eigen::Matrix4d>>& tools,
                       double timestamp);
Bytes PackImage(const std::string& device, const GrayImage& image, double timestamp,
                int components = 1, int scalar_type = 3 /* uint8 */);
// The same message in header version 2: extended header, content, metadata; CRC and size
// recomputed (what an OpenIGTLink 3 peer sends).
Bytes ToVersion2(const Bytes& version1, const std::map<std::string, std::string>& metadata);

// A test image whose pixels encode (x, y, seed), so a received copy can be checked exactly.
GrayImage PatternImage(int width, int height, int seed);
// A rigid pose that differs per index.
Eigen::Matrix4d PatternPose(int index);

}  // namespace uscal::testing
