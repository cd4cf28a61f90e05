#pragma once
// What the live view shows (issue 9): frame rates, dropped frames, the last pose of each
// tool with its frames named, each device's health, recording progress and the trigger
// counter (the pedal indicator flashes when it changes). A snapshot, copied out under a lock.
#include <string>
#include <utility>
#include <vector>

#include "devices/acquisition_machine.h"
#include "devices/device.h"

namespace uscal {

struct DeviceHealth {
  std::string device;
  DeviceStatus status = DeviceStatus::kConnected;
  bool reported = false;  // false until the device's first status event
  std::string message;
};

struct AcquisitionStats {
  AcquisitionState state = AcquisitionState::kIdle;
  long long frames_received = 0;
  // Lost upstream (gaps in the source's frame numbers) or dropped by the component's queue.
  long long frames_dropped = 0;
  // Paired frames whose pose of a required tool is INVALID (missing or too far in time).
  long long frames_without_pose = 0;
  long long frames_recorded = 0;
  // Messages the devices received and could not use (a corrupt header, a failed CRC, an
  // image of another device, ...), counted by reason in the order the reasons appeared.
  std::vector<std::pair<std::string, long long>> skipped;
  long long triggers = 0;
  double video_rate_hz = 0;    // over the last two seconds of frame timestamps
  double tracker_rate_hz = 0;  // samples of the first required tool, same window
  double last_frame_timestamp = 0;
  std::vector<ToolPose> last_poses;  // newest sample of each tool
  std::vector<DeviceHealth> devices;
  std::string recording_path;  // empty when not recording
  // "device: message" of the first failure since the devices were started ("" if none);
  // kept when stopping the other devices reports more statuses.
  std::string failure;

  long long MessagesSkipped() const;
  void CountSkipped(const std::string& reason);

  // One line: "Recording: 24.9 frames/s, tracker 25.0 Hz, 120 recorded, 0 dropped, ...",
  // ending with the skipped messages and their reasons when there are any.
  std::string BriefReport() const;
  // The brief line, each device's health, and each tool's pose as tracker_from_<tool>.
  std::string FullReport() const;
};

}  // namespace uscal
