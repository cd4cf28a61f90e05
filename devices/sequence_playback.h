#pragma once
// Replays a tracked sequence as a live video source and tracker, at its recorded timing
// (or faster): each frame's transforms are delivered as tool poses, then its image, both
// with the recorded timestamp, so the acquisition component pairs them as they were paired.
// Sources: an .igs.mha/.igs.mhd file, streamed frame by frame (a long recording need not fit
// in memory), a sequence made when the device starts (the simulated device pair,
// devices/simulated_ultrasound.h), or frames made one at a time as they are due (the
// simulated operator who follows the live calibration's advice).
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"
#include "devices/device.h"
#include "devices/device_thread.h"

namespace uscal {

struct PlaybackOptions {
  // 1: the recorded timing; 2: twice as fast. Must be > 0 (an unpaced source would only
  // overflow the component's queue).
  double speed = 1;
  bool deliver_images = true;  // false: a tracker only
  bool deliver_poses = true;   // false: a video source only

  bool IsValid(std::string* why) const;
};

class SequencePlayback : public VideoSource, public Tracker {
 public:
  // Yields the frames in order; false at the end.
  using FrameStream = std::function<bool(TrackedFrame*)>;

  // Reads the file's header now (InputError if it is not a readable sequence), the frames
  // while playing (a file truncated in the middle ends the playback with kFailed).
  SequencePlayback(const std::string& path, PlaybackOptions options);
  // `make` runs on the device's thread when it starts (it may take a while: the simulator
  // renders); an InputError it throws becomes kFailed.
  SequencePlayback(std::string name, std::string orientation, std::function<TrackedSequence()> make,
                   PlaybackOptions options);
  // `open` runs on the device's thread when it starts; the stream it gives runs there too,
  // once per frame just before the frame is due.
  SequencePlayback(std::string name, std::string orientation, std::function<FrameStream()> open,
                   PlaybackOptions options);
  ~SequencePlayback() override;

  std::string name() const override { return name_; }
  std::string ImageOrientation() const override { return orientation_; }
  bool DeliversImages() const override { return options_.deliver_images; }
  std::vector<std::string> ToolNames() const override;
  void Start(DeviceSink* sink) override;
  void Stop() override;

 private:
  void Play(DeviceSink* sink, const DeviceThread& thread);
  FrameStream Open();
  void Deliver(DeviceSink* sink, const TrackedFrame& frame, long long index);

  std::string name_;
  std::string orientation_;
  std::string path_;                        // file playback
  std::function<FrameStream()> open_;      // made or streamed playback
  PlaybackOptions options_;
  mutable std::mutex tools_mutex_;
  std::vector<std::string> tools_;
  DeviceThread thread_;  // last member: joined first
};

}  // namespace uscal
