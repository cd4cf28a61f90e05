#pragma once
// Live acquisition (issue 9; Yaniv 2011's acquisition component): runs a set of devices, pairs
// every image with the tracker poses at the image's timestamp, shows it live, and records
// continuously (plane phantoms) or one frame per trigger (wire phantoms) to an .igs.mha that
// is complete after every frame (core/io/sequence_recorder.h), so a crash loses nothing
// already received. With AcquisitionOptions::poses_only_tool set, the tracker alone sets the
// pace instead: every sample of that tool is a frame without an image (a pivot calibration).
//
// Threads. The component owns one thread, its "acquisition thread". Devices deliver on their
// own threads into a sink that only appends to the component's queue (bounded for video
// frames); requests from any thread (GUI, CLI) are appended to the same queue. The
// acquisition thread drains the queue in order, turns requests and device events into
// inputs of the state machine (devices/acquisition_machine.h), pairs and records frames. So
// the machine is driven by one thread only, and device threads never wait for the disk.
// Observers are called on the acquisition thread: the GUI forwards them to its own thread
// (queued signals), it never computes in them.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "core/data/tracked_frame.h"
#include "devices/acquisition_machine.h"
#include "devices/acquisition_options.h"
#include "devices/acquisition_stats.h"
#include "devices/device.h"
#include "devices/pose_history.h"

namespace uscal {

class SequenceRecorder;

// All observers run on the acquisition thread; any may be empty.
struct AcquisitionObserver {
  std::function<void(AcquisitionState from, AcquisitionInput input, AcquisitionState to)>
      on_transition;
  // An invalid request (or device outcome) for the current state: nothing changed.
  std::function<void(AcquisitionState state, AcquisitionInput input)> on_rejected;
  // One line for the user: device status changes, recording results, errors.
  std::function<void(const std::string& line)> on_message;
  // Every paired frame, recorded or not (the live view).
  std::function<void(const TrackedFrame& frame)> on_frame;
  // Every frame written to the recording, with its index in the file (a live calibration
  // keeps the observations of exactly the recorded frames).
  std::function<void(const TrackedFrame& frame, long long index)> on_recorded;
  // Every trigger press (the foot pedal), in any state: a capture while capturing, and for a
  // live calibration of the cross-wire the confirmation of its suggestion.
  std::function<void(const TriggerEvent& event)> on_trigger;
};

class AcquisitionComponent {
 public:
  // At most one of `devices` may be a VideoSource (its timestamps and frame numbers are the
  // recording's). Throws std::invalid_argument for invalid options or two video sources.
  AcquisitionComponent(AcquisitionOptions options, std::vector<std::shared_ptr<Device>> devices,
                       AcquisitionObserver observer = {});
  // Finishes a recording in progress (the file keeps every frame written), stops the devices
  // and joins the acquisition thread.
  ~AcquisitionComponent();
  AcquisitionComponent(const AcquisitionComponent&) = delete;
  AcquisitionComponent& operator=(const AcquisitionComponent&) = delete;

  // Requests: thread safe, return at once; outcomes arrive through the observer, the state
  // and the stats. A request the current state does not accept is rejected and reported.
  void RequestConnect();
  void RequestDisconnect();
  void RequestStartRecording(const RecordingOptions& recording);
  void RequestStartCapturing(const RecordingOptions& recording);
  void RequestCapture();
  void RequestStop();

  AcquisitionState state() const { return state_.load(); }
  // Whether the current state accepts `input` (to enable buttons). Thread safe.
  bool Accepts(AcquisitionInput input) const;
  AcquisitionStats stats() const;
  // Blocks until the state is one of `states` (returns it) or `timeout_s` passes (nullopt).
  std::optional<AcquisitionState> WaitForState(std::initializer_list<AcquisitionState> states,
                                               double timeout_s) const;

  // The machine's diagram (Graphviz DOT and SCXML), exported from the running table.
  static std::string DiagramDot();
  static std::string DiagramScxml();

 private:
  struct Request {
    AcquisitionInput input;
    RecordingOptions recording;  // for the two start requests
  };
  struct Quit {};
  using Payload = std::variant<Request, VideoFrame, ToolPose, TriggerEvent, DeviceStatusEvent,
                               SkippedMessage, Quit>;
  struct Item {
    long long sequence = 0;  // arrival order
    int generation = 0;      // which connection the device event belongs to; 0: a request
    double arrival_s = 0;    // DeviceClockSeconds() when queued
    Payload payload;
  };
  struct PendingImage {
    long long sequence = 0;
    double arrival_s = 0;
    VideoFrame frame;
    double pose_time = 0;  // frame.timestamp + video_time_offset_s (poses only: the sample's)
  };
  class QueueSink;

  void Enqueue(int generation, Payload payload);
  void Run();
  void Handle(Item& item);
  void HandleRequest(const Request& request);
  void HandleVideoFrame(const Item& item, VideoFrame frame);
  void CountReceivedFrame(double timestamp, double arrival_s);
  // Rates fall to 0 when nothing arrived for the rate window (a silent peer).
  void ExpireRates(double now);
  void CheckWallLimit(double now);
  void HandleToolPose(const Item& item, const ToolPose& pose);
  void HandleStatus(const DeviceStatusEvent& event);
  void Process(AcquisitionInput input);
  // Pairs the images whose tracker data is complete (or waited long enough); all of them
  // when `flush`.
  void PairPendingImages(bool flush);
  void Deliver(const PendingImage& pending);
  bool ShouldRecord(const PendingImage& pending) const;
  void Record(const TrackedFrame& frame);
  void CheckStopFinished();
  void Message(const std::string& line);
  void Publish();

  // Actions of the machine.
  void StartDevices();
  void StopDevices();
  void StartRecording(bool on_trigger);
  void ArmCapture();
  void BeginStop();
  void EndAtLimit();
  void FinishRecording();
  void AbortRecording();
  void DropRecording();
  void ReturnToSourceEndIfEnded();
  void ReportSourceEnd();
  void CloseRecorder(const std::string& why);
  void CheckLimits(const TrackedFrame& frame);

  const AcquisitionOptions options_;
  const std::vector<std::shared_ptr<Device>> devices_;
  const AcquisitionObserver observer_;
  std::string orientation_ = "MF";

  // Shared between threads.
  mutable std::mutex queue_mutex_;
  std::condition_variable queue_changed_;
  std::deque<Item> queue_;
  int queued_frames_ = 0;
  long long next_sequence_ = 1;
  std::atomic<long long> queue_drops_{0};
  std::atomic<long long> upstream_drops_{0};
  std::optional<long long> last_frame_number_;  // of the last frame queued (or dropped)
  int last_numbered_generation_ = 0;
  std::atomic<int> generation_{0};
  std::atomic<AcquisitionState> state_{AcquisitionState::kIdle};
  mutable std::mutex state_mutex_;
  mutable std::condition_variable state_changed_;
  mutable std::mutex stats_mutex_;
  AcquisitionStats stats_;
  std::vector<std::pair<AcquisitionState, AcquisitionInput>> accepted_;  // immutable

  // Owned by the acquisition thread.
  std::unique_ptr<AcquisitionMachine> machine_;
  std::unique_ptr<QueueSink> sink_;
  AcquisitionStats working_stats_;
  PoseHistory poses_;
  std::deque<PendingImage> pending_;
  std::deque<double> frame_times_;
  std::optional<double> last_frame_arrival_s_, last_tracker_arrival_s_;
  double recording_started_s_ = 0;   // DeviceClockSeconds() at the start
  long long poses_only_frames_ = 0;  // frames numbered from the poses (poses only)
  long long last_item_sequence_ = 0;
  int process_depth_ = 0;
  struct Transition {
    AcquisitionState from;
    AcquisitionInput input;
    AcquisitionState to;
  };
  std::vector<Transition> pending_transitions_;  // of the outermost Process() under way
  bool source_ended_ = false;
  // The recording: which frames go to the file is decided by arrival order, so a frame
  // received before a request (or a trigger) is never attributed to it.
  bool recording_open_ = false;
  RecordingOptions recording_;
  RecordingOptions requested_recording_;
  bool on_trigger_ = false;
  long long record_after_sequence_ = 0;    // frames that arrived after the start request
  long long write_until_sequence_ = 0;     // ... and up to the stop (LLONG_MAX until then)
  long long capture_after_sequence_ = -1;  // on trigger: a frame after this arrival; -1 none
  std::optional<double> first_recorded_time_;
  std::unique_ptr<SequenceRecorder> recorder_;
  int recorder_width_ = 0, recorder_height_ = 0;
  bool recorder_failed_ = false;
  std::optional<double> last_delivered_time_;
  std::deque<double> tracker_times_;

  std::thread thread_;  // last: joined before the members above go away
};

}  // namespace uscal
