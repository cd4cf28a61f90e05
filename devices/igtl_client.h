#pragma once
// An OpenIGTLink client (openigtlink.org): connects to PLUS Server or 3D Slicer's OpenIGTLink
// server, receives IMAGE and TRANSFORM messages by device name, and delivers them as a video
// source and a tracker over one connection. It greets the peer with one header-version-1
// message and sends nothing else (devices/igtl_messages.h). The stream is framed by
// devices/igtl_framer.h: a corrupt message is skipped (and counted through
// DeviceSink::OnMessageSkipped), never trusted. After a drop, or read_timeout_s without a
// byte (a peer stalled, even inside a message), it reconnects on its own for up to
// reconnect_timeout_s, reporting kConnectionLost, then kReconnected once a message arrives
// on the new connection; else it gives up with kFailed.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "devices/device.h"
#include "devices/device_thread.h"

namespace uscal {

struct IgtlClientOptions {
  std::string host = "127.0.0.1";
  int port = 18944;  // the OpenIGTLink default, PLUS Server's and Slicer's
  // IMAGE messages of this device name only; empty: any (PLUS names it "Image_Reference"
  // or after its channel).
  std::string image_device;
  // The TRANSFORM (or TDATA tool) that is the probe's pose. Every device keeps the
  // sender's name when it reads as a PLUS transform name ("ProbeToReference" is recorded
  // as ProbeToReference); a bare name gets "ToTracker" appended, except the probe's, which
  // is ProbeToTracker (IgtlTransformName).
  std::string probe_device = "ProbeToTracker";
  double connect_timeout_s = 5;    // the first connection: retried until then
  double reconnect_timeout_s = 5;  // after a drop: retried until then; 0 gives up at once
  double retry_interval_s = 0.25;
  // No byte for this long: the peer is taken for stalled, and the connection reopened.
  // PLUS Server streams continuously; a Slicer scene that sends only on change needs more.
  double read_timeout_s = 3;
  // Stamp messages on arrival (DeviceClockSeconds) instead of with the sender's
  // timestamps: needed when the other devices of the set are local (a frame grabber).
  bool use_arrival_time = false;
  // A header declaring a larger body is taken for corruption (never allocated) and
  // skipped. 64 MiB holds a 4096 x 4096 RGBA image.
  size_t max_message_bytes = size_t{64} << 20;

  bool IsValid(std::string* why) const;
  // "HOST:PORT" -> host and port; false (and why) when malformed.
  bool SetAddress(const std::string& host_port, std::string* why);
};

// The PLUS transform name of an OpenIGTLink device: the sender's when it reads as one
// ("ProbeToReference"), ProbeToTracker for a bare `probe_device`, else the name with
// "ToTracker" appended. Characters other than letters, digits and '_' become '_', so a
// name never breaks the recorded file or a terminal.
std::string IgtlTransformName(const std::string& device, const std::string& probe_device);

class IgtlClient : public VideoSource, public Tracker {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit IgtlClient(IgtlClientOptions options);
  ~IgtlClient() override;

  std::string name() const override;
  std::vector<std::string> ToolNames() const override;
  void Start(DeviceSink* sink) override;
  void Stop() override;

  // The PLUS transform name a TRANSFORM device (or TDATA tool) is recorded under.
  std::string TransformNameFor(const std::string& device) const {
    return IgtlTransformName(device, options_.probe_device);
  }

 private:
  class Session;
  void Run(DeviceSink* sink, const DeviceThread& thread);

  IgtlClientOptions options_;
  mutable std::mutex tools_mutex_;
  std::vector<std::string> tools_;
  DeviceThread thread_;  // last member: joined first
};

}  // namespace uscal
