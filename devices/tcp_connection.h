#pragma once
// A TCP client connection with the timeouts a live device needs: connecting gives up after a
// deadline, and reads wait (up to a timeout) in short slices so that a stop request ends them at
// once (a blocking read would keep a device thread alive after the user pressed Disconnect).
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

  enum class ReadResult { kOk, kClosed, kStopped, kTimedOut };
  // Reads what has arrived, at most `size` bytes, into `data` (`*received` of them), waiting
  // up to timeout_s for the first byte. kClosed when the peer closed or reset the connection
  // (with `error` saying which), kStopped when `thread` was asked to stop, kTimedOut when
  // nothing came.
  ReadResult ReadSome(void* data, size_t size, double timeout_s, const DeviceThread& thread,
                      size_t* received, std::string* error);
  // Sends everything; false (and `error`) when the connection is broken.
  bool WriteAll(const void* data, size_t size, std::string* error);

 private:
  explicit TcpConnection(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace uscal
