#pragma once
// A TCP client connection with the timeouts a live device needs: connecting gives up after a
// deadline, and reads wait in short slices so that a stop request ends them at once (a
// blocking read would keep a device thread alive after the user pressed Disconnect).
#include <cstddef>
#include <memory>
#include <string>

#include "devices/device_thread.h"

namespace uscal {

class TcpConnection {
 public:
  // Connects to host:port within timeout_s; nullptr and `error` set when it cannot.
  static std::unique_ptr<TcpConnection> Connect(const std::string& host, int port,
                                                double timeout_s, std::string* error);
  ~TcpConnection();
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  enum class ReadResult { kOk, kClosed, kStopped };
  // Reads exactly `size` bytes. kClosed when the peer closed or reset the connection (with
  // `error` saying which), kStopped when `thread` was asked to stop.
  ReadResult ReadExactly(void* data, size_t size, const DeviceThread& thread, std::string* error);
  // Sends everything; false (and `error`) when the connection is broken.
  bool WriteAll(const void* data, size_t size, std::string* error);

 private:
  explicit TcpConnection(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace uscal
