#include "devices/igtl_client.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "core/geometry/frames.h"
#include "core/util/log.h"
#include "devices/device_clock.h"
#include "devices/igtl_messages.h"
#include "devices/tcp_connection.h"

namespace uscal {

bool IgtlClientOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (host.empty()) return fail("the OpenIGTLink host is empty");
  if (port < 1 || port > 65535) return fail("the OpenIGTLink port must be 1 to 65535");
  if (probe_device.empty()) return fail("the probe's TRANSFORM device name is empty");
  if (!(connect_timeout_s > 0)) return fail("connect_timeout_s must be > 0");
  if (!(reconnect_timeout_s >= 0)) return fail("reconnect_timeout_s must be >= 0");
  if (!(retry_interval_s > 0)) return fail("retry_interval_s must be > 0");
  if (max_message_bytes < 1024) return fail("max_message_bytes must be at least 1024");
  return true;
}

bool IgtlClientOptions::SetAddress(const std::string& host_port, std::string* why) {
  const size_t colon = host_port.rfind(':');
  const std::string port_text = colon == std::string::npos ? "" : host_port.substr(colon + 1);
  if (colon == std::string::npos || colon == 0 || port_text.empty() || port_text.size() > 5 ||
      port_text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port_text) < 1 || std::stoi(port_text) > 65535) {
    if (why != nullptr) *why = "'" + host_port + "' is not HOST:PORT (e.g. 127.0.0.1:18944)";
    return false;
  }
  host = host_port.substr(0, colon);
  port = std::stoi(port_text);
  return true;
}

namespace {

std::string Address(const IgtlClientOptions& options) {
  return options.host + ":" + std::to_string(options.port);
}

// Connects and greets, retrying (a server that is starting, a server that restarts) until
// `timeout_s` passes or the thread is asked to stop.
std::unique_ptr<TcpConnection> ConnectWithin(const IgtlClientOptions& options, double timeout_s,
                                             const DeviceThread& thread, std::string* error) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const std::vector<unsigned char> hello = EncodeIgtlHello();
  while (!thread.stop_requested()) {
    const double remaining = std::chrono::duration<double>(deadline - Clock::now()).count();
    auto connection =
        TcpConnection::Connect(options.host, options.port, std::clamp(remaining, 0.05, 1.0), error);
    if (connection != nullptr && connection->WriteAll(hello.data(), hello.size(), error)) {
      return connection;
    }
    if (remaining <= options.retry_interval_s || !thread.SleepFor(options.retry_interval_s)) break;
  }
  return nullptr;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", s);
  return text;
}

}  // namespace

// One connection's receive loop; returns why it ended (the peer closed, a corrupt stream).
class IgtlClient::Session {
 public:
  Session(IgtlClient* client, DeviceSink* sink, const DeviceThread& thread, long long* frames)
      : client_(client), sink_(sink), thread_(thread), frames_(frames) {}

  std::string Receive(TcpConnection* connection) {
    const IgtlClientOptions& options = client_->options_;
    unsigned char header_bytes[kIgtlHeaderSize];
    std::vector<unsigned char> body;
    std::string error;
    while (true) {
      if (connection->ReadExactly(header_bytes, kIgtlHeaderSize, thread_, &error) !=
          TcpConnection::ReadResult::kOk) {
        return error;
      }
      const IgtlHeader header = ParseIgtlHeader(header_bytes);
      if (header.body_size > options.max_message_bytes) {
        return "a " + header.type + " message claims " + std::to_string(header.body_size) +
               " bytes, over the " + std::to_string(options.max_message_bytes) +
               "-byte limit: the stream is corrupt";
      }
      body.resize(header.body_size);
      if (connection->ReadExactly(body.data(), body.size(), thread_, &error) !=
          TcpConnection::ReadResult::kOk) {
        return error;
      }
      Deliver(header, DecodeIgtlMessage(header, body));
    }
  }

 private:
  void Deliver(const IgtlHeader& header, IgtlContent content) {
    const IgtlClientOptions& options = client_->options_;
    if (!content.problem.empty()) {
      // Once per kind of problem: a peer sending 30 bad images a second must not flood the log.
      if (reported_.insert(header.device + content.problem).second) {
        LogWarning(client_->name() + ": " + header.device + ": " + content.problem + " (skipped)");
      }
      return;
    }
    const double timestamp = options.use_arrival_time || header.timestamp == 0
                                 ? DeviceClockSeconds()
                                 : header.timestamp;
    if (auto* transform = std::get_if<IgtlTransform>(&content.value)) {
      const std::string tool = client_->TransformNameFor(header.device);
      {
        std::lock_guard<std::mutex> lock(client_->tools_mutex_);
        auto& tools = client_->tools_;
        if (std::find(tools.begin(), tools.end(), tool) == tools.end()) tools.push_back(tool);
      }
      sink_->OnToolPose({tool, transform->matrix, transform->status, timestamp});
    } else if (auto* image = std::get_if<IgtlImage>(&content.value)) {
      if (!options.image_device.empty() && header.device != options.image_device) return;
      sink_->OnVideoFrame({image->image, timestamp, (*frames_)++, true});
    }
  }

  IgtlClient* client_;
  DeviceSink* sink_;
  const DeviceThread& thread_;
  long long* frames_;
  std::set<std::string> reported_;
};

IgtlClient::IgtlClient(IgtlClientOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("OpenIGTLink client: " + why);
}

IgtlClient::~IgtlClient() { Stop(); }

std::string IgtlClient::name() const { return "OpenIGTLink " + Address(options_); }

std::vector<std::string> IgtlClient::ToolNames() const {
  std::lock_guard<std::mutex> lock(tools_mutex_);
  return tools_;
}

std::string IgtlClient::TransformNameFor(const std::string& device) const {
  if (device == options_.probe_device) return kTrackerFromProbe.PlusName();
  TransformName parsed;
  return ParsePlusTransformName(device, &parsed) ? parsed.PlusName() : device + "ToTracker";
}

void IgtlClient::Start(DeviceSink* sink) {
  thread_.Start([this, sink](const DeviceThread& thread) { Run(sink, thread); });
}

void IgtlClient::Stop() { thread_.Stop(); }

void IgtlClient::Run(DeviceSink* sink, const DeviceThread& thread) {
  std::string error;
  std::unique_ptr<TcpConnection> connection =
      ConnectWithin(options_, options_.connect_timeout_s, thread, &error);
  if (connection == nullptr) {
    if (!thread.stop_requested()) {
      sink->OnDeviceStatus({name(), DeviceStatus::kFailed,
                            "cannot connect to " + Address(options_) + " (" + error +
                                "): is PLUS Server or Slicer's OpenIGTLink server listening there?"});
    }
    return;
  }
  sink->OnDeviceStatus({name(), DeviceStatus::kConnected, ""});
  long long frames = 0;
  Session session(this, sink, thread, &frames);
  while (true) {
    const std::string why = session.Receive(connection.get());
    connection.reset();
    if (thread.stop_requested()) return;
    if (options_.reconnect_timeout_s <= 0) {
      sink->OnDeviceStatus({name(), DeviceStatus::kFailed, "connection lost: " + why});
      return;
    }
    sink->OnDeviceStatus({name(), DeviceStatus::kConnectionLost,
                          why + "; reconnecting for " + Seconds(options_.reconnect_timeout_s)});
    connection = ConnectWithin(options_, options_.reconnect_timeout_s, thread, &error);
    if (connection == nullptr) {
      if (!thread.stop_requested()) {
        sink->OnDeviceStatus({name(), DeviceStatus::kFailed,
                              "connection lost (" + why + ") and not restored within " +
                                  Seconds(options_.reconnect_timeout_s)});
      }
      return;
    }
    sink->OnDeviceStatus({name(), DeviceStatus::kReconnected, ""});
  }
}

}  // namespace uscal
