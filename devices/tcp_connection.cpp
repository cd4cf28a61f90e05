#include "devices/tcp_connection.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace uscal {

namespace {
constexpr int kReadSliceMs = 100;  // how often a waiting read checks for a stop request

std::string ErrnoText(int err) { return std::strerror(err); }

// One attempt on one address; the socket fd or -1 with `error`.
int ConnectOne(const addrinfo& address, int timeout_ms, std::string* error) {
  const int fd = ::socket(address.ai_family, address.ai_socktype | SOCK_CLOEXEC, address.ai_protocol);
  if (fd < 0) {
    *error = ErrnoText(errno);
    return -1;
  }
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  int rc = ::connect(fd, address.ai_addr, address.ai_addrlen);
  if (rc < 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    rc = ::poll(&p, 1, timeout_ms);
    if (rc == 0) {
      *error = "timed out";
      ::close(fd);
      return -1;
    }
    int so_error = 0;
    socklen_t len = sizeof(so_error);
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (rc < 0 || so_error != 0) {
      *error = ErrnoText(rc < 0 ? errno : so_error);
      ::close(fd);
      return -1;
    }
  } else if (rc < 0) {
    *error = ErrnoText(errno);
    ::close(fd);
    return -1;
  }
  ::fcntl(fd, F_SETFL, flags);  // back to blocking; reads poll first
  const int one = 1;
  // Poses are small messages sent at 30+ Hz: do not let Nagle delay them.
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return fd;
}
}  // namespace

std::unique_ptr<TcpConnection> TcpConnection::Connect(const std::string& host, int port,
                                                      double timeout_s, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* addresses = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &addresses);
  if (rc != 0) {
    *error = "cannot resolve host '" + host + "': " + ::gai_strerror(rc);
    return nullptr;
  }
  const int timeout_ms = static_cast<int>(timeout_s * 1000);
  int fd = -1;
  for (const addrinfo* a = addresses; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ConnectOne(*a, timeout_ms, error);
  }
  ::freeaddrinfo(addresses);
  if (fd < 0) return nullptr;
  return std::unique_ptr<TcpConnection>(new TcpConnection(fd));
}

TcpConnection::~TcpConnection() { ::close(fd_); }

TcpConnection::ReadResult TcpConnection::ReadSome(void* data, size_t size, double timeout_s,
                                                  const DeviceThread& thread, size_t* received,
                                                  std::string* error) {
  *received = 0;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  while (true) {
    if (thread.stop_requested()) return ReadResult::kStopped;
    if (std::chrono::steady_clock::now() >= deadline) return ReadResult::kTimedOut;
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, kReadSliceMs);
    if (ready == 0 || (ready < 0 && errno == EINTR)) continue;
    if (ready < 0) {
      *error = ErrnoText(errno);
      return ReadResult::kClosed;
    }
    const ssize_t n = ::recv(fd_, data, size, 0);
    if (n == 0) {
      *error = "the peer closed the connection";
      return ReadResult::kClosed;
    }
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      *error = ErrnoText(errno);
      return ReadResult::kClosed;
    }
    *received = static_cast<size_t>(n);
    return ReadResult::kOk;
  }
}

bool TcpConnection::WriteAll(const void* data, size_t size, std::string* error) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::send(fd_, bytes + done, size - done, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      *error = ErrnoText(errno);
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace uscal
