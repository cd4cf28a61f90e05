#include "devices/igtl_client.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/geometry/frames.h"
#include "core/util/log.h"
#include "core/util/printable.h"
#include "devices/device_clock.h"
#include "devices/igtl_framer.h"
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
  if (!(read_timeout_s > 0)) return fail("the read timeout must be > 0 s");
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

// One connection's receive loop; returns why it ended (the peer closed, went silent).
class IgtlClient::Session {
 public:
  Session(IgtlClient* client, DeviceSink* sink, const DeviceThread& thread, long long* frames)
      : client_(client), sink_(sink), thread_(thread), frames_(frames) {}

  // `on_message` is called on the first valid message of the connection. Ends when no
  // valid message came for read_timeout_s: a peer silent, stalled inside a message, or
  // sending only what the framer rejects.
  std::string Receive(TcpConnection* connection, double read_timeout_s,
                      const std::function<void()>& on_message) {
    using Clock = std::chrono::steady_clock;
    IgtlFramer framer(client_->options_.max_message_bytes);
    std::vector<unsigned char> chunk(size_t{1} << 18);
    bool first = true;
    Clock::time_point last_message = Clock::now();
    std::string error;
    // Delivers what the framer has; true when a message came.
    const auto drain = [&] {
      bool any = false;
      while (std::optional<IgtlFramerEvent> event = framer.Next()) {
        if (auto* skip = std::get_if<IgtlSkip>(&*event)) {
          Skip(IgtlSkipReasonName(skip->reason), skip->detail);
          continue;
        }
        any = true;
        auto& message = std::get<IgtlFramedMessage>(*event);
        if (first) {
          first = false;
          if (on_message) on_message();
        }
        Deliver(message.header, DecodeIgtlMessage(message.header, message.body));
      }
      return any;
    };
    while (true) {
      const double left =
          read_timeout_s - std::chrono::duration<double>(Clock::now() - last_message).count();
      size_t received = 0;
      const TcpConnection::ReadResult result =
          left <= 0
              ? TcpConnection::ReadResult::kTimedOut
              : connection->ReadSome(chunk.data(), chunk.size(), left, thread_, &received, &error);
      if (result == TcpConnection::ReadResult::kTimedOut) {
        // A header whose body never completes may have swallowed good messages: look
        // inside what came before giving the connection up.
        const size_t pending = framer.pending_bytes();
        if (std::optional<IgtlSkip> skip = framer.AbandonPending()) {
          Skip(IgtlSkipReasonName(skip->reason), skip->detail);
        }
        if (drain()) {
          last_message = Clock::now();
          continue;
        }
        return "no message for " + Seconds(read_timeout_s) +
               (pending > 0
                    ? " (stalled with " + std::to_string(pending) + " bytes of a message received)"
                    : "") +
               ": the peer is silent";
      }
      if (result != TcpConnection::ReadResult::kOk) return error;
      framer.Append(chunk.data(), received);
      if (drain()) last_message = Clock::now();
    }
  }

 private:
  // Counted every time; told once per reason, so a peer sending 30 bad images a second
  // does not flood the log (the stats count them all).
  void Skip(const std::string& reason, const std::string& detail) {
    sink_->OnMessageSkipped({client_->name(), reason});
    if (reported_.insert(reason).second) {
      LogWarning(client_->name() + ": " + detail + " (skipped: " + reason + ")");
    }
  }

  void Deliver(const IgtlHeader& header, IgtlContent content) {
    const IgtlClientOptions& options = client_->options_;
    const std::string device = EscapeUnprintable(content.device);
    if (!content.problem.empty()) {
      Skip("unusable " + EscapeUnprintable(header.type), device + ": " + content.problem);
      return;
    }
    const double timestamp = options.use_arrival_time || header.timestamp == 0
                                 ? DeviceClockSeconds()
                                 : header.timestamp;
    if (auto* transform = std::get_if<IgtlTransform>(&content.value)) {
      Pose(content.device, transform->matrix, transform->status, timestamp);
    } else if (auto* data = std::get_if<IgtlTrackingData>(&content.value)) {
      DeliverTrackingData(content.device, *data, timestamp);
    } else if (auto* image = std::get_if<IgtlImage>(&content.value)) {
      if (!options.image_device.empty() && content.device != options.image_device &&
          header.device != options.image_device) {
        Skip("another IMAGE device", device + " is not --image-device " + options.image_device);
        return;
      }
      sink_->OnVideoFrame({image->image, timestamp, (*frames_)++, true});
    } else {
      Skip("type " + EscapeUnprintable(header.type) + " not used", device + ": not recorded");
    }
  }

  // PLUS sends the tools in view; a tool of this stream missing from a message is INVALID.
  void DeliverTrackingData(const std::string& device, const IgtlTrackingData& data,
                           double timestamp) {
    std::set<std::string>& known = tracking_tools_[device];
    std::set<std::string> seen;
    for (const auto& [tool, matrix] : data.tools) {
      if (tool.empty()) {
        Skip("unnamed TDATA tool", EscapeUnprintable(device) + ": a tool without a name");
        continue;
      }
      Pose(tool, matrix, TransformStatus::kOk, timestamp);
      seen.insert(tool);
      known.insert(tool);
    }
    for (const std::string& tool : known) {
      if (seen.count(tool) == 0)
        Pose(tool, Eigen::Matrix4d::Identity(), TransformStatus::kInvalid, timestamp);
    }
  }

  void Pose(const std::string& device, const Eigen::Matrix4d& matrix, TransformStatus status,
            double timestamp) {
    const std::string tool = client_->TransformNameFor(device);
    {
      std::lock_guard<std::mutex> lock(client_->tools_mutex_);
      auto& tools = client_->tools_;
      if (std::find(tools.begin(), tools.end(), tool) == tools.end()) tools.push_back(tool);
    }
    sink_->OnToolPose({tool, matrix, status, timestamp});
  }

  IgtlClient* client_;
  DeviceSink* sink_;
  const DeviceThread& thread_;
  long long* frames_;
  std::set<std::string> reported_;
  std::map<std::string, std::set<std::string>> tracking_tools_;  // TDATA device -> its tools
};

std::string IgtlTransformName(const std::string& device, const std::string& probe_device) {
  std::string name = device;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  }
  TransformName parsed;
  if (ParsePlusTransformName(name, &parsed)) return parsed.PlusName();
  if (device == probe_device) return kTrackerFromProbe.PlusName();
  return name + "ToTracker";
}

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
  // After a loss: restored once a message arrives on a new connection before `deadline`
  // (a server that accepts and dies at once is not back).
  bool restoring = false;
  std::string lost_why;
  std::chrono::steady_clock::time_point deadline;
  const auto remaining_s = [&] {
    return std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
  };
  while (true) {
    const double timeout_s = restoring
                                 ? std::min(std::max(remaining_s(), 0.05), options_.read_timeout_s)
                                 : options_.read_timeout_s;
    const std::string why = session.Receive(connection.get(), timeout_s, [&] {
      if (!restoring) return;
      restoring = false;
      sink->OnDeviceStatus({name(), DeviceStatus::kReconnected, ""});
    });
    connection.reset();
    if (thread.stop_requested()) return;
    if (!restoring) {
      if (options_.reconnect_timeout_s <= 0) {
        sink->OnDeviceStatus({name(), DeviceStatus::kFailed, "connection lost: " + why});
        return;
      }
      sink->OnDeviceStatus({name(), DeviceStatus::kConnectionLost,
                            why + "; reconnecting for " + Seconds(options_.reconnect_timeout_s)});
      restoring = true;
      lost_why = why;
      deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(options_.reconnect_timeout_s));
    }
    if (remaining_s() > 0) connection = ConnectWithin(options_, remaining_s(), thread, &error);
    if (connection == nullptr) {
      if (!thread.stop_requested()) {
        sink->OnDeviceStatus({name(), DeviceStatus::kFailed,
                              "connection lost (" + lost_why + ") and not restored within " +
                                  Seconds(options_.reconnect_timeout_s)});
      }
      return;
    }
  }
}

}  // namespace uscal
