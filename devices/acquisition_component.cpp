#include "devices/acquisition_component.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <stdexcept>

#include "core/io/sequence_recorder.h"
#include "core/util/errors.h"
#include "core/util/log.h"
#include "devices/device_clock.h"

namespace uscal {

namespace {
constexpr double kRateWindowS = 2.0;  // frame and tracker rates are measured over this span
constexpr const char* kSourceEndedText =
    "the source has ended: every frame of it was delivered, nothing more will arrive; "
    "connect again to start it over";
constexpr auto kIdleWake = std::chrono::milliseconds(20);  // pairing timeouts are checked this often

double RateOver(const std::deque<double>& times) {
  if (times.size() < 2) return 0;
  const double span = times.back() - times.front();
  return span > 0 ? (times.size() - 1) / span : 0;
}

void PushTime(std::deque<double>* times, double t) {
  times->push_back(t);
  while (!times->empty() && times->front() < t - kRateWindowS) times->pop_front();
}
}  // namespace

// Device threads call this; it only appends to the component's queue.
class AcquisitionComponent::QueueSink : public DeviceSink {
 public:
  QueueSink(AcquisitionComponent* owner, int generation)
      : owner_(owner), generation_(generation) {}
  void OnVideoFrame(VideoFrame frame) override { owner_->Enqueue(generation_, std::move(frame)); }
  void OnToolPose(ToolPose pose) override { owner_->Enqueue(generation_, std::move(pose)); }
  void OnTrigger(TriggerEvent event) override { owner_->Enqueue(generation_, std::move(event)); }
  void OnDeviceStatus(DeviceStatusEvent event) override {
    owner_->Enqueue(generation_, std::move(event));
  }
  void OnMessageSkipped(SkippedMessage skipped) override {
    owner_->Enqueue(generation_, std::move(skipped));
  }

 private:
  AcquisitionComponent* owner_;
  int generation_;
};

AcquisitionComponent::AcquisitionComponent(AcquisitionOptions options,
                                           std::vector<std::shared_ptr<Device>> devices,
                                           AcquisitionObserver observer)
    : options_(std::move(options)),
      devices_(std::move(devices)),
      observer_(std::move(observer)),
      poses_(options_.max_pose_gap_s, options_.required_tools) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("acquisition options: " + why);
  int video_sources = 0;
  for (const auto& device : devices_) {
    if (device == nullptr) throw std::invalid_argument("acquisition: a device is null");
    const auto* video = dynamic_cast<const VideoSource*>(device.get());
    if (video != nullptr && video->DeliversImages()) {
      orientation_ = video->ImageOrientation();
      ++video_sources;
    }
    working_stats_.devices.push_back(DeviceHealth{device->name(), DeviceStatus::kConnected, false, ""});
  }
  if (video_sources > 1) {
    throw std::invalid_argument("acquisition: at most one video source per device set");
  }

  AcquisitionActions actions;
  actions.start_devices = [this] { StartDevices(); };
  actions.stop_devices = [this] { StopDevices(); };
  actions.start_recording = [this] { StartRecording(false); };
  actions.start_capturing = [this] { StartRecording(true); };
  actions.arm_capture = [this] { ArmCapture(); };
  actions.begin_stop = [this] { BeginStop(); };
  actions.end_at_limit = [this] { EndAtLimit(); };
  actions.finish_recording = [this] { FinishRecording(); };
  actions.abort_recording = [this] { AbortRecording(); };
  actions.drop_recording = [this] { DropRecording(); };
  actions.report_source_end = [this] { ReportSourceEnd(); };
  actions.restart_devices = [this] {
    StopDevices();
    StartDevices();
  };
  machine_ = MakeAcquisitionMachine(actions);
  for (const auto& t : machine_->table()) accepted_.emplace_back(t.from, t.input);
  machine_->SetTransitionObserver([this](AcquisitionState from, AcquisitionInput input,
                                         AcquisitionState to) {
    working_stats_.state = to;
    // Told after the stats are published (Process), so an observer that reads them on
    // hearing of a transition sees what the transition's actions did.
    pending_transitions_.push_back({from, input, to});
  });
  machine_->SetRejectionObserver([this](AcquisitionState state, AcquisitionInput input) {
    Message(std::string("rejected ") + AcquisitionInputName(input) + ": not valid while " +
            AcquisitionStateName(state) +
            (state == AcquisitionState::kSourceEnded ? std::string(" (") + kSourceEndedText + ")"
                                                     : ""));
    if (observer_.on_rejected) observer_.on_rejected(state, input);
  });
  Publish();
  thread_ = std::thread([this] { Run(); });
}

AcquisitionComponent::~AcquisitionComponent() {
  Enqueue(0, Quit{});
  thread_.join();
}

void AcquisitionComponent::RequestConnect() { Enqueue(0, Request{AcquisitionInput::kRequestConnect, {}}); }
void AcquisitionComponent::RequestDisconnect() {
  Enqueue(0, Request{AcquisitionInput::kRequestDisconnect, {}});
}
void AcquisitionComponent::RequestStartRecording(const RecordingOptions& recording) {
  Enqueue(0, Request{AcquisitionInput::kRequestStartRecording, recording});
}
void AcquisitionComponent::RequestStartCapturing(const RecordingOptions& recording) {
  Enqueue(0, Request{AcquisitionInput::kRequestStartCapturing, recording});
}
void AcquisitionComponent::RequestCapture() { Enqueue(0, Request{AcquisitionInput::kRequestCapture, {}}); }
void AcquisitionComponent::RequestStop() { Enqueue(0, Request{AcquisitionInput::kRequestStop, {}}); }

bool AcquisitionComponent::Accepts(AcquisitionInput input) const {
  const AcquisitionState now = state_.load();
  return std::find(accepted_.begin(), accepted_.end(), std::make_pair(now, input)) !=
         accepted_.end();
}

AcquisitionStats AcquisitionComponent::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

std::optional<AcquisitionState> AcquisitionComponent::WaitForState(
    std::initializer_list<AcquisitionState> states, double timeout_s) const {
  const auto in_states = [&] {
    return std::find(states.begin(), states.end(), state_.load()) != states.end();
  };
  std::unique_lock<std::mutex> lock(state_mutex_);
  if (!state_changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), in_states)) {
    return std::nullopt;
  }
  return state_.load();
}

std::string AcquisitionComponent::DiagramDot() { return MakeAcquisitionMachine({})->ToDot(); }
std::string AcquisitionComponent::DiagramScxml() { return MakeAcquisitionMachine({})->ToScxml(); }

void AcquisitionComponent::Enqueue(int generation, Payload payload) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    const auto* frame = std::get_if<VideoFrame>(&payload);
    const bool is_frame = frame != nullptr;
    if (is_frame) {
      // Gaps in the source's numbering were lost upstream (counted here, before this queue
      // drops anything itself, so no frame is counted twice).
      if (generation != last_numbered_generation_) last_frame_number_.reset();
      if (last_frame_number_ && frame->frame_number > *last_frame_number_ + 1) {
        upstream_drops_.fetch_add(frame->frame_number - *last_frame_number_ - 1);
      }
      last_frame_number_ = frame->frame_number;
      last_numbered_generation_ = generation;
    }
    if (is_frame && queued_frames_ >= options_.max_queued_frames) {
      queue_drops_.fetch_add(1);
      return;
    }
    if (is_frame) ++queued_frames_;
    queue_.push_back(Item{next_sequence_++, generation, DeviceClockSeconds(), std::move(payload)});
  }
  queue_changed_.notify_one();
}

void AcquisitionComponent::Run() {
  bool quit = false;
  while (!quit) {
    std::deque<Item> batch;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_changed_.wait_for(lock, kIdleWake, [this] { return !queue_.empty(); });
      batch.swap(queue_);
      queued_frames_ = 0;
    }
    for (Item& item : batch) {
      if (std::holds_alternative<Quit>(item.payload)) {
        quit = true;
        continue;
      }
      Handle(item);
    }
    PairPendingImages(false);
    const double now = DeviceClockSeconds();
    ExpireRates(now);
    CheckWallLimit(now);
    CheckStopFinished();
    Publish();
  }
  // Going away: keep every frame already received, then release the devices.
  if (recording_open_) {
    PairPendingImages(true);
    CloseRecorder("the acquisition component was closed");
  }
  StopDevices();
  Publish();
}

void AcquisitionComponent::Handle(Item& item) {
  last_item_sequence_ = item.sequence;
  // Events from a connection that was stopped since are stale: drop them.
  if (item.generation != 0 && item.generation != generation_.load()) return;
  std::visit(
      [&](auto& payload) {
        using T = std::decay_t<decltype(payload)>;
        if constexpr (std::is_same_v<T, Request>) {
          HandleRequest(payload);
        } else if constexpr (std::is_same_v<T, VideoFrame>) {
          HandleVideoFrame(item, std::move(payload));
        } else if constexpr (std::is_same_v<T, ToolPose>) {
          HandleToolPose(item, payload);
        } else if constexpr (std::is_same_v<T, TriggerEvent>) {
          ++working_stats_.triggers;
          if (observer_.on_trigger) observer_.on_trigger(payload);
          Process(AcquisitionInput::kRequestCapture);
        } else if constexpr (std::is_same_v<T, DeviceStatusEvent>) {
          HandleStatus(payload);
        } else if constexpr (std::is_same_v<T, SkippedMessage>) {
          working_stats_.CountSkipped(payload.reason);
        }
      },
      item.payload);
}

void AcquisitionComponent::HandleRequest(const Request& request) {
  const bool starts_recording = request.input == AcquisitionInput::kRequestStartRecording ||
                                request.input == AcquisitionInput::kRequestStartCapturing;
  if (starts_recording) {
    std::string why;
    if (!request.recording.IsValid(&why)) {
      Message("cannot record: " + why);
      if (observer_.on_rejected) observer_.on_rejected(machine_->state(), request.input);
      return;
    }
    requested_recording_ = request.recording;
  }
  Process(request.input);
}

void AcquisitionComponent::HandleVideoFrame(const Item& item, VideoFrame frame) {
  if (!options_.poses_only_tool.empty()) return;  // the tracker sets the pace
  CountReceivedFrame(frame.timestamp, item.arrival_s);
  const double pose_time = frame.timestamp + options_.video_time_offset_s;
  pending_.push_back(PendingImage{item.sequence, item.arrival_s, std::move(frame), pose_time});
}

void AcquisitionComponent::CountReceivedFrame(double timestamp, double arrival_s) {
  ++working_stats_.frames_received;
  last_frame_arrival_s_ = arrival_s;
  working_stats_.last_frame_timestamp = timestamp;
  PushTime(&frame_times_, timestamp);
  working_stats_.video_rate_hz = RateOver(frame_times_);
}

void AcquisitionComponent::HandleToolPose(const Item& item, const ToolPose& pose) {
  poses_.Add(pose);
  if (!poses_.tools().empty() && pose.transform == poses_.tools().front()) {
    PushTime(&tracker_times_, pose.timestamp);
    working_stats_.tracker_rate_hz = RateOver(tracker_times_);
    last_tracker_arrival_s_ = item.arrival_s;
  }
  if (pose.transform != options_.poses_only_tool) return;
  // Poses only: this sample is a frame without an image, paired, shown and recorded as an
  // image would be (the other tools interpolated at its time).
  CountReceivedFrame(pose.timestamp, item.arrival_s);
  VideoFrame frame;
  frame.timestamp = pose.timestamp;
  frame.frame_number = poses_only_frames_++;
  pending_.push_back(PendingImage{item.sequence, item.arrival_s, std::move(frame), pose.timestamp});
}

void AcquisitionComponent::HandleStatus(const DeviceStatusEvent& event) {
  bool all_connected = true;
  for (DeviceHealth& health : working_stats_.devices) {
    if (health.device == event.device) {
      health.status = event.status;
      health.reported = true;
      health.message = event.message;
    }
    all_connected = all_connected && health.reported &&
                    (health.status == DeviceStatus::kConnected ||
                     health.status == DeviceStatus::kReconnected ||
                     health.status == DeviceStatus::kEnded);
  }
  Message(event.device + ": " + DeviceStatusName(event.status) +
          (event.message.empty() ? "" : ": " + event.message));
  switch (event.status) {
    case DeviceStatus::kConnected:
    case DeviceStatus::kReconnected:
      if (machine_->state() == AcquisitionState::kConnecting && all_connected) {
        Process(AcquisitionInput::kConnectSucceeded);
      }
      break;
    case DeviceStatus::kFailed:
      if (working_stats_.failure.empty()) working_stats_.failure = event.device + ": " + event.message;
      Process(machine_->state() == AcquisitionState::kConnecting ? AcquisitionInput::kConnectFailed
                                                             : AcquisitionInput::kDeviceFailed);
      break;
    case DeviceStatus::kEnded:
      // Frames queued before the end are still paired and written while stopping.
      source_ended_ = true;
      Process(AcquisitionInput::kSourceEnded);
      break;
    case DeviceStatus::kConnectionLost:
      break;
  }
}

void AcquisitionComponent::Process(AcquisitionInput input) {
  // Inputs pushed by actions are queued by the machine and processed before the outermost
  // Process() returns; only then are the stats and the state published, so a thread that
  // sees the new state (WaitForState) also sees what its actions did.
  ++process_depth_;
  machine_->Process(input);
  if (--process_depth_ > 0) return;
  Publish();
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    state_.store(machine_->state());
  }
  state_changed_.notify_all();
  const std::vector<Transition> transitions = std::move(pending_transitions_);
  pending_transitions_.clear();
  if (observer_.on_transition) {
    for (const Transition& t : transitions) observer_.on_transition(t.from, t.input, t.to);
  }
}

void AcquisitionComponent::PairPendingImages(bool flush) {
  const double now = DeviceClockSeconds();
  while (!pending_.empty()) {
    const PendingImage& next = pending_.front();
    const bool waited_enough = now - next.arrival_s >= options_.pairing_timeout_s;
    if (!flush && !poses_.Settled(next.pose_time) && !waited_enough) break;
    const PendingImage pending = std::move(pending_.front());
    pending_.pop_front();
    Deliver(pending);
  }
  // Keep what later images can still need: samples from one gap before the oldest waiting
  // (or last paired) image onwards.
  const std::optional<double> keep_from =
      pending_.empty() ? last_delivered_time_ : std::optional<double>(pending_.front().pose_time);
  if (keep_from) poses_.ForgetBefore(*keep_from - options_.max_pose_gap_s);
}

void AcquisitionComponent::Deliver(const PendingImage& pending) {
  TrackedFrame frame;
  frame.image = pending.frame.image;
  frame.image_ok = pending.frame.image_ok;
  frame.timestamp = pending.pose_time;
  frame.unfiltered_timestamp = pending.frame.timestamp;
  frame.frame_number = pending.frame.frame_number;
  for (auto& [tool, transform] : poses_.PosesAt(pending.pose_time)) {
    frame.transforms[tool] = transform;
  }
  last_delivered_time_ = pending.pose_time;
  for (const std::string& tool : options_.required_tools) {
    if (!frame.transforms.at(tool).ok()) {
      ++working_stats_.frames_without_pose;
      break;
    }
  }
  if (observer_.on_frame) observer_.on_frame(frame);
  if (ShouldRecord(pending)) Record(frame);
}

bool AcquisitionComponent::ShouldRecord(const PendingImage& pending) const {
  if (!recording_open_ || recorder_failed_) return false;
  if (pending.sequence <= record_after_sequence_ || pending.sequence > write_until_sequence_) {
    return false;
  }
  return !on_trigger_ ||
         (capture_after_sequence_ >= 0 && pending.sequence > capture_after_sequence_);
}

void AcquisitionComponent::Record(const TrackedFrame& frame) {
  const double span = first_recorded_time_ ? frame.timestamp - *first_recorded_time_ : 0;
  if (recording_.max_duration_s > 0 && span >= recording_.max_duration_s) {
    CheckLimits(frame);  // this frame is past the limit: not written
    return;
  }
  if (recorder_ != nullptr && (frame.image.width() != recorder_width_ ||
                               frame.image.height() != recorder_height_)) {
    ++working_stats_.frames_dropped;
    Message("frame " + std::to_string(frame.frame_number.value_or(0)) + " is " +
            std::to_string(frame.image.width()) + " x " + std::to_string(frame.image.height()) +
            ", the recording " + std::to_string(recorder_width_) + " x " +
            std::to_string(recorder_height_) + ": not recorded");
    return;
  }
  try {
    if (recorder_ == nullptr) {
      recorder_ = std::make_unique<SequenceRecorder>(recording_.path, frame.image.width(),
                                                     frame.image.height(), orientation_);
      recorder_width_ = frame.image.width();
      recorder_height_ = frame.image.height();
    }
    recorder_->AddFrame(frame);
  } catch (const InputError& e) {
    Message(std::string("recording failed: ") + e.what());
    recorder_failed_ = true;
    Process(AcquisitionInput::kRecorderFailed);
    return;
  }
  if (!first_recorded_time_) first_recorded_time_ = frame.timestamp;
  ++working_stats_.frames_recorded;
  if (observer_.on_recorded) observer_.on_recorded(frame, working_stats_.frames_recorded - 1);
  if (on_trigger_) {
    capture_after_sequence_ = -1;  // one frame per trigger
    Message("captured frame " + std::to_string(working_stats_.frames_recorded));
  }
  CheckLimits(frame);
}

void AcquisitionComponent::CheckLimits(const TrackedFrame& frame) {
  const bool frames_done =
      recording_.max_frames > 0 && working_stats_.frames_recorded >= recording_.max_frames;
  const bool time_done = recording_.max_duration_s > 0 && first_recorded_time_ &&
                         frame.timestamp - *first_recorded_time_ >= recording_.max_duration_s;
  if (!frames_done && !time_done) return;
  const AcquisitionState now = machine_->state();
  if (now == AcquisitionState::kRecording || now == AcquisitionState::kCapturing) {
    Process(AcquisitionInput::kLimitReached);
  } else {
    EndAtLimit();  // already stopping: just write nothing more
  }
}

void AcquisitionComponent::ExpireRates(double now) {
  // The rates are measured over the timestamps of what arrived; without this, the last
  // rate would stay on show through any silence.
  if (last_frame_arrival_s_ && now - *last_frame_arrival_s_ > kRateWindowS) {
    frame_times_.clear();
    working_stats_.video_rate_hz = 0;
  }
  if (last_tracker_arrival_s_ && now - *last_tracker_arrival_s_ > kRateWindowS) {
    tracker_times_.clear();
    working_stats_.tracker_rate_hz = 0;
  }
}

void AcquisitionComponent::CheckWallLimit(double now) {
  const AcquisitionState state = machine_->state();
  if (recording_.max_wall_s <= 0 || now - recording_started_s_ < recording_.max_wall_s ||
      (state != AcquisitionState::kRecording && state != AcquisitionState::kCapturing)) {
    return;
  }
  char line[128];
  std::snprintf(line, sizeof(line), "%g s since the start: stopping whatever the devices deliver",
                recording_.max_wall_s);
  Message(line);
  Process(AcquisitionInput::kRequestStop);
}

void AcquisitionComponent::CheckStopFinished() {
  if (machine_->state() != AcquisitionState::kStopping) return;
  for (const PendingImage& pending : pending_) {
    if (ShouldRecord(pending)) return;  // still to be written
  }
  Process(AcquisitionInput::kStopFinished);
}

void AcquisitionComponent::Message(const std::string& line) {
  LogInfo("acquisition: " + line);
  if (observer_.on_message) observer_.on_message(line);
}

void AcquisitionComponent::Publish() {
  working_stats_.last_poses.clear();
  for (const std::string& tool : poses_.tools()) {
    if (auto latest = poses_.Latest(tool)) working_stats_.last_poses.push_back(*latest);
  }
  working_stats_.recording_path = recording_open_ ? recording_.path : "";
  std::lock_guard<std::mutex> lock(stats_mutex_);
  stats_ = working_stats_;
  stats_.frames_dropped += queue_drops_.load() + upstream_drops_.load();
}

void AcquisitionComponent::StartDevices() {
  generation_.fetch_add(1);
  sink_ = std::make_unique<QueueSink>(this, generation_.load());
  for (DeviceHealth& health : working_stats_.devices) {
    health.reported = false;
    health.message.clear();
  }
  working_stats_.failure.clear();
  poses_ = PoseHistory(options_.max_pose_gap_s, options_.required_tools);
  pending_.clear();
  last_delivered_time_.reset();
  source_ended_ = false;
  if (devices_.empty()) {
    Message("no devices to connect");
    Process(AcquisitionInput::kConnectFailed);
    return;
  }
  for (const auto& device : devices_) device->Start(sink_.get());
}

void AcquisitionComponent::StopDevices() {
  for (const auto& device : devices_) device->Stop();
  generation_.fetch_add(1);  // whatever they queued before stopping is stale now
  pending_.clear();
}

void AcquisitionComponent::StartRecording(bool on_trigger) {
  recording_ = requested_recording_;
  recording_open_ = true;
  recorder_failed_ = false;
  on_trigger_ = on_trigger;
  record_after_sequence_ = last_item_sequence_;
  write_until_sequence_ = LLONG_MAX;
  capture_after_sequence_ = -1;
  first_recorded_time_.reset();
  recording_started_s_ = DeviceClockSeconds();
  working_stats_.frames_recorded = 0;
  Message((on_trigger ? "capturing one frame per trigger to " : "recording to ") + recording_.path);
}

void AcquisitionComponent::ArmCapture() { capture_after_sequence_ = last_item_sequence_; }

void AcquisitionComponent::BeginStop() { write_until_sequence_ = last_item_sequence_; }

void AcquisitionComponent::EndAtLimit() { write_until_sequence_ = -1; }

void AcquisitionComponent::FinishRecording() {
  CloseRecorder("");
  ReturnToSourceEndIfEnded();
}

void AcquisitionComponent::AbortRecording() {
  PairPendingImages(true);
  CloseRecorder("a device failed");
  StopDevices();
}

void AcquisitionComponent::DropRecording() {
  CloseRecorder("the file could not be written");
  ReturnToSourceEndIfEnded();
}

void AcquisitionComponent::ReturnToSourceEndIfEnded() {
  // The recording ended back in Connected; a source that ended meanwhile (or ended it) leaves
  // nothing to record, so on to SourceEnded before anyone can ask for a recording.
  if (source_ended_) Process(AcquisitionInput::kSourceEnded);
}

void AcquisitionComponent::ReportSourceEnd() { Message(kSourceEndedText); }

void AcquisitionComponent::CloseRecorder(const std::string& why) {
  const long long frames = working_stats_.frames_recorded;
  std::string line;
  if (recorder_ != nullptr) {
    try {
      recorder_->Close();
    } catch (const InputError& e) {
      Message(std::string("closing the recording: ") + e.what());
    }
    recorder_.reset();
    line = recording_.path + " holds " + std::to_string(frames) + " frame" +
           (frames == 1 ? "" : "s");
  } else {
    line = "nothing recorded (no frame arrived), " + recording_.path + " not written";
  }
  Message(why.empty() ? line : why + ": " + line);
  recording_open_ = false;
}

}  // namespace uscal
