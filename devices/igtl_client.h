#pragma once
// An OpenIGTLink client (openigtlink.org): connects to PLUS Server or 3D Slicer's OpenIGTLink
// server, receives IMAGE and TRANSFORM messages by device name, and delivers them as a video
// source and a tracker over one connection. It greets the peer with one header-version-1
// message and sends nothing else (devices/igtl_messages.h). After a drop it reconnects on its
// own, for up to reconnect_timeout_s, reporting kConnectionLost and kReconnected; then it
// gives up with kFailed.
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
  // The TRANSFORM device that is the probe's pose, recorded as ProbeToTracker. Other
  // devices keep their name when it reads as a PLUS transform name ("StylusToTracker"),
  // else get "ToTracker" appended.
  std::string probe_device = "ProbeToTracker";
  double connect_timeout_s = 5;    // the first connection: retried until then
  double reconnect_timeout_s = 5;  // after a drop: retried until then; 0 gives up at once
  double retry_interval_s = 0.25;
  // Stamp messages on arrival (DeviceClockSeconds) instead of with the sender's
  // timestamps: needed when the other devices of the set are local (a frame grabber).
  bool use_arrival_time = false;
  // A larger body is taken for a corrupt stream (never allocated): the connection is
  // dropped and reopened. 64 MiB holds a 4096 x 4096 RGBA image.
  size_t max_message_bytes = size_t{64} << 20;

  bool IsValid(std::string* why) const;
  // "HOST:PORT" -> host and port; false (and why) when malformed.
  bool SetAddress(const std::string& host_port, std::string* why);
};

class IgtlClient : public VideoSource, public Tracker {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit IgtlClient(IgtlClientOptions options);
  ~IgtlClient() override;

  std::string name() const override;
  std::vector<std::string> ToolNames() const override;
  void Start(DeviceSink* sink) override;
  void Stop() override;

  // The PLUS transform name a TRANSFORM device is recorded under.
  std::string TransformNameFor(const std::string& device) const;

 private:
  class Session;
  void Run(DeviceSink* sink, const DeviceThread& thread);

  IgtlClientOptions options_;
  mutable std::mutex tools_mutex_;
  std::vector<std::string> tools_;
  DeviceThread thread_;  // last member: joined first
};

}  // namespace uscal
