#include "devices/sequence_playback.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"

namespace uscal {

bool PlaybackOptions::IsValid(std::string* why) const {
  if (!(speed > 0)) {
    if (why != nullptr) *why = "playback speed must be > 0";
    return false;
  }
  if (!deliver_images && !deliver_poses) {
    if (why != nullptr) *why = "playback delivers neither images nor poses";
    return false;
  }
  return true;
}

namespace {
void CheckOptions(const PlaybackOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
}
}  // namespace

SequencePlayback::SequencePlayback(const std::string& path, PlaybackOptions options)
    : name_("playback " + path), path_(path), options_(options) {
  CheckOptions(options_);
  const SequenceMetafileReader reader(path);  // validates the header now
  orientation_ = reader.info().orientation.empty() ? "MF" : reader.info().orientation;
}

SequencePlayback::SequencePlayback(std::string name, std::string orientation,
                                   std::function<TrackedSequence()> make, PlaybackOptions options)
    : SequencePlayback(
          std::move(name), std::move(orientation),
          [make = std::move(make)]() -> FrameStream {
            auto sequence = std::make_shared<TrackedSequence>(make());
            auto next = std::make_shared<size_t>(0);
            return [sequence, next](TrackedFrame* frame) {
              if (*next >= sequence->frames.size()) return false;
              *frame = sequence->frames[(*next)++];
              return true;
            };
          },
          options) {}

SequencePlayback::SequencePlayback(std::string name, std::string orientation,
                                   std::function<FrameStream()> open, PlaybackOptions options)
    : name_(std::move(name)),
      orientation_(std::move(orientation)),
      open_(std::move(open)),
      options_(options) {
  CheckOptions(options_);
}

SequencePlayback::~SequencePlayback() { Stop(); }

std::vector<std::string> SequencePlayback::ToolNames() const {
  std::lock_guard<std::mutex> lock(tools_mutex_);
  return tools_;
}

void SequencePlayback::Start(DeviceSink* sink) {
  thread_.Start([this, sink](const DeviceThread& thread) { Play(sink, thread); });
}

void SequencePlayback::Stop() { thread_.Stop(); }

SequencePlayback::FrameStream SequencePlayback::Open() {
  if (!path_.empty()) {
    auto reader = std::make_shared<SequenceMetafileReader>(path_);
    return [reader](TrackedFrame* frame) { return reader->ReadNextFrame(frame); };
  }
  return open_();
}

void SequencePlayback::Play(DeviceSink* sink, const DeviceThread& thread) {
  using Clock = std::chrono::steady_clock;
  long long index = 0;
  try {
    FrameStream read = Open();
    sink->OnDeviceStatus({name_, DeviceStatus::kConnected, ""});
    const Clock::time_point start = Clock::now();
    double first_timestamp = 0;
    TrackedFrame frame;
    while (!thread.stop_requested() && read(&frame)) {
      if (index == 0) first_timestamp = frame.timestamp;
      // Deliver at the recorded time relative to the first frame, scaled by the speed.
      const double due_s = std::max(0.0, frame.timestamp - first_timestamp) / options_.speed;
      if (!thread.SleepUntil(start + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(due_s)))) {
        return;
      }
      Deliver(sink, frame, index++);
    }
  } catch (const InputError& e) {
    sink->OnDeviceStatus({name_, DeviceStatus::kFailed, e.what()});
    return;
  }
  if (!thread.stop_requested()) {
    sink->OnDeviceStatus(
        {name_, DeviceStatus::kEnded, "replayed " + std::to_string(index) + " frames"});
  }
}

void SequencePlayback::Deliver(DeviceSink* sink, const TrackedFrame& frame, long long index) {
  if (options_.deliver_poses) {
    for (const auto& [name, transform] : frame.transforms) {
      {
        std::lock_guard<std::mutex> lock(tools_mutex_);
        if (std::find(tools_.begin(), tools_.end(), name) == tools_.end()) tools_.push_back(name);
      }
      sink->OnToolPose({name, transform.matrix, transform.status, frame.timestamp});
    }
  }
  if (options_.deliver_images && !frame.image.empty()) {
    sink->OnVideoFrame({frame.image, frame.timestamp, frame.frame_number.value_or(index),
                        frame.image_ok});
  }
}

}  // namespace uscal
