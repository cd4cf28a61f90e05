#include "devices/igtl_transform_server.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <stdexcept>

#include "core/util/errors.h"
#include "devices/device_clock.h"
#include "devices/igtl_messages.h"

namespace uscal {

namespace {
constexpr int kPollMs = 50;  // how often the thread looks at stop requests and new transforms

std::string PeerName(const sockaddr_storage& address) {
  char host[NI_MAXHOST] = "?", service[NI_MAXSERV] = "?";
  ::getnameinfo(reinterpret_cast<const sockaddr*>(&address), sizeof(address), host, sizeof(host),
                service, sizeof(service), NI_NUMERICHOST | NI_NUMERICSERV);
  return std::string(host) + ":" + service;
}
}  // namespace

bool IgtlServerOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (bind_address.empty()) return fail("the address to bind is empty");
  if (port < 0 || port > 65535) return fail("the port must be 0 to 65535");
  if (device.empty() || device.size() > 20) {
    return fail("the device name must be 1 to 20 characters (OpenIGTLink's header field)");
  }
  return true;
}

IgtlTransformServer::IgtlTransformServer(IgtlServerOptions options,
                                         std::function<void(const std::string&)> on_event)
    : options_(std::move(options)), on_event_(std::move(on_event)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("OpenIGTLink server: " + why);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* addresses = nullptr;
  const std::string service = std::to_string(options_.port);
  const int rc = ::getaddrinfo(options_.bind_address.c_str(), service.c_str(), &hints, &addresses);
  if (rc != 0) {
    throw InputError("cannot listen on '" + options_.bind_address + "': " + ::gai_strerror(rc));
  }
  std::string error = "no address";
  for (const addrinfo* a = addresses; a != nullptr && listen_fd_ < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 8) == 0) {
      listen_fd_ = fd;
    } else {
      error = std::strerror(errno);
      ::close(fd);
    }
  }
  ::freeaddrinfo(addresses);
  if (listen_fd_ < 0) {
    throw InputError("cannot listen on " + options_.bind_address + ":" + service + ": " + error);
  }
  sockaddr_storage bound{};
  socklen_t size = sizeof(bound);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&bound), &size);
  port_ = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                      : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  thread_ = std::thread([this] { Run(); });
}

IgtlTransformServer::~IgtlTransformServer() {
  stop_.store(true);
  thread_.join();
  ::close(listen_fd_);
}

std::string IgtlTransformServer::address() const {
  return options_.bind_address + ":" + std::to_string(port_);
}

void IgtlTransformServer::SetTransform(const Eigen::Matrix4d& matrix) {
  std::lock_guard<std::mutex> lock(mutex_);
  transform_ = matrix;
  changed_ = true;
}

void IgtlTransformServer::SendTo(int fd, const std::vector<unsigned char>& message,
                                 std::vector<int>* dead) {
  size_t done = 0;
  while (done < message.size()) {
    const ssize_t n = ::send(fd, message.data() + done, message.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      dead->push_back(fd);
      return;
    }
    done += static_cast<size_t>(n);
  }
  sent_.fetch_add(1);
}

void IgtlTransformServer::Run() {
  std::map<int, std::string> clients;  // fd -> peer address
  std::vector<unsigned char> discard(4096);
  const auto event = [this](const std::string& line) {
    if (on_event_) on_event_(line);
  };
  while (!stop_.load()) {
    std::vector<pollfd> fds = {{listen_fd_, POLLIN, 0}};
    for (const auto& client : clients) fds.push_back({client.first, POLLIN, 0});
    ::poll(fds.data(), fds.size(), kPollMs);
    std::optional<Eigen::Matrix4d> transform;
    bool send_all = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      transform = transform_;
      send_all = changed_;
      changed_ = false;
    }
    const auto message = [&] {
      return EncodeIgtlTransform(options_.device, *transform, DeviceClockSeconds());
    };
    std::vector<int> dead;
    // Clients that sent something (read and ignored) or left.
    for (size_t i = 1; i < fds.size(); ++i) {
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      const ssize_t n = ::recv(fds[i].fd, discard.data(), discard.size(), MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) dead.push_back(fds[i].fd);
    }
    if (send_all && transform) {
      const std::vector<unsigned char> bytes = message();
      for (const auto& client : clients) SendTo(client.first, bytes, &dead);
    }
    if (fds[0].revents & POLLIN) {
      sockaddr_storage peer{};
      socklen_t size = sizeof(peer);
      const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &size, SOCK_CLOEXEC);
      if (fd >= 0) {
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
        clients[fd] = PeerName(peer);
        clients_.store(static_cast<int>(clients.size()));
        event("client " + clients[fd] + " connected");
        if (transform) SendTo(fd, message(), &dead);
      }
    }
    std::sort(dead.begin(), dead.end());
    dead.erase(std::unique(dead.begin(), dead.end()), dead.end());
    for (const int fd : dead) {
      event("client " + clients[fd] + " left");
      clients.erase(fd);
      ::close(fd);
    }
    clients_.store(static_cast<int>(clients.size()));
  }
  for (const auto& client : clients) ::close(client.first);
}

}  // namespace uscal
