#pragma once
// The device layer's interfaces (issue 9; Yaniv 2011 "acquisition components"): a video source
// delivers B-scans with timestamps, a tracker delivers named tool poses with status and
// timestamps, a trigger delivers "capture now" events. One device may play several roles (an
// OpenIGTLink connection carries both images and transforms).
//
// Threads: every device delivers from its own thread, through a DeviceSink whose methods are
// thread safe. The acquisition component's sink only queues what it receives; its own thread
// drains the queue into its state machine (devices/acquisition_component.h), so no device
// thread ever runs component logic.
//
// Failures: a device never throws out of Start() or its thread. Connecting, losing the
// connection, giving up and reaching the end of a recording arrive as DeviceStatusEvents.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/gray_image.h"
#include "core/data/tracked_frame.h"

namespace uscal {

// Timestamps are seconds in the device's time base. Devices of one set share a time base:
// the simulated pair and playback use the recording's time, live devices use
// DeviceClockSeconds() (devices/device_clock.h) or the peer's clock (OpenIGTLink).
struct VideoFrame {
  GrayImage image;
  double timestamp = 0;
  // Consecutive numbers from the source; a gap means frames were lost upstream.
  long long frame_number = 0;
  bool image_ok = true;
};

struct ToolPose {
  // PLUS transform name of the tool's pose: "ProbeToTracker" is tracker_from_probe.
  std::string transform;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // mm
  TransformStatus status = TransformStatus::kOk;          // kInvalid: tool not seen
  double timestamp = 0;
};

struct TriggerEvent {
  std::string source;  // the trigger device's name
};

enum class DeviceStatus {
  kConnected,       // ready; data may follow
  kConnectionLost,  // the device retries on its own; data pauses
  kReconnected,     // back after kConnectionLost
  kFailed,          // gave up (cannot open, refused, retries exhausted); no more data
  kEnded,           // a finite source (file, playback) delivered everything
};

const char* DeviceStatusName(DeviceStatus status);

// A message from the device that carried no usable data: counted by reason (the stats and
// the final summary of a recording say how many and why).
struct SkippedMessage {
  std::string device;
  std::string reason;  // a short category: "bad header", "CRC failure", "unusable IMAGE", ...
};

struct DeviceStatusEvent {
  std::string device;
  DeviceStatus status = DeviceStatus::kConnected;
  std::string message;  // one line for the user: what happened and what to do
};

class DeviceSink {
 public:
  virtual ~DeviceSink() = default;
  // Called from device threads, possibly concurrently: implementations must be thread safe
  // and return quickly.
  virtual void OnVideoFrame(VideoFrame frame) = 0;
  virtual void OnToolPose(ToolPose pose) = 0;
  virtual void OnTrigger(TriggerEvent event) = 0;
  virtual void OnDeviceStatus(DeviceStatusEvent event) = 0;
  // Only devices that parse a stream skip messages: others never call it.
  virtual void OnMessageSkipped(SkippedMessage /*skipped*/) {}
};

class Device {
 public:
  virtual ~Device() = default;
  // Shown to the user and used in messages: "OpenIGTLink 127.0.0.1:18944".
  virtual std::string name() const = 0;
  // Starts the device's thread and returns at once. The outcome of connecting arrives on
  // `sink` as kConnected or kFailed. `sink` must outlive Stop().
  virtual void Start(DeviceSink* sink) = 0;
  // Ends the device's thread and joins it: once Stop() returns, the sink is not called
  // again. Safe to call twice, or without Start().
  virtual void Stop() = 0;
};

class VideoSource : public virtual Device {
 public:
  // PLUS orientation of the frames (formats.md 1.1), written into the recorded file.
  virtual std::string ImageOrientation() const { return "MF"; }
  // False when this device is configured to deliver no images (a playback used as a
  // tracker only).
  virtual bool DeliversImages() const { return true; }
};

class Tracker : public virtual Device {
 public:
  // PLUS transform names of the tools this tracker reports, as far as known now (an
  // OpenIGTLink peer reveals its device names as it sends them).
  virtual std::vector<std::string> ToolNames() const = 0;
};

// Delivers TriggerEvents (foot pedal, space bar). No members beyond Device: the role tells
// the GUI which devices to show as triggers (the pedal indicator).
class Trigger : public virtual Device {};

}  // namespace uscal
