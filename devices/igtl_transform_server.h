#pragma once
// An OpenIGTLink server that publishes one transform (the calibration's ImageToProbe) to
// every client: 3D Slicer's OpenIGTLinkIF connects as a client and shows it as a transform
// node named after the device. Each client gets the transform on connecting and again on
// every SetTransform() (a new calibration). Messages are header version 1 TRANSFORMs
// (devices/igtl_messages.h), which every OpenIGTLink peer reads; what clients send (Slicer's
// STATUS and GET_ queries) is read and ignored. Binds to 127.0.0.1 unless told otherwise:
// an OpenIGTLink port has no authentication.
#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace uscal {

struct IgtlServerOptions {
  std::string bind_address = "127.0.0.1";  // "0.0.0.0": every interface
  int port = 18944;                        // the OpenIGTLink default; 0: any free port
  std::string device = "ImageToProbe";     // the TRANSFORM's device name (PLUS's name)

  bool IsValid(std::string* why) const;
};

class IgtlTransformServer {
 public:
  // Listens at once. Throws InputError when the address cannot be bound (port in use, no
  // such address) and std::invalid_argument for invalid options. `on_event` gets one line
  // per client connecting or leaving, on the server's thread.
  explicit IgtlTransformServer(IgtlServerOptions options,
                               std::function<void(const std::string& line)> on_event = {});
  ~IgtlTransformServer();
  IgtlTransformServer(const IgtlTransformServer&) = delete;
  IgtlTransformServer& operator=(const IgtlTransformServer&) = delete;

  int port() const { return port_; }  // the bound port (useful with port 0)
  std::string address() const;        // "127.0.0.1:18944"
  const std::string& device() const { return options_.device; }

  // The transform clients get from now on; sent at once to every connected client.
  // Thread safe.
  void SetTransform(const Eigen::Matrix4d& matrix);
  int client_count() const { return clients_.load(); }
  long long messages_sent() const { return sent_.load(); }

 private:
  void Run();
  void SendTo(int fd, const std::vector<unsigned char>& message, std::vector<int>* dead);

  const IgtlServerOptions options_;
  const std::function<void(const std::string&)> on_event_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::mutex mutex_;
  std::optional<Eigen::Matrix4d> transform_;  // guarded by mutex_
  bool changed_ = false;                      // guarded by mutex_: not yet sent to all
  std::atomic<int> clients_{0};
  std::atomic<long long> sent_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: joined before the members above go away
};

}  // namespace uscal
