#pragma once
// Calibrate while scanning (issue 20): a component (Qt-free, its own machine,
// live_calibration_machine.h) that takes the paired frames of an acquisition, segments each
// with its phantom's method (live_frame_segmenter.h: Prager's line detector for the plane
// phantoms, the labelled wire dots for wire phantoms with N patterns, suggestions the user
// confirms for the cross-wire), keeps the observations (appended to a lines or points CSV as
// they come: crash-safe), and re-solves the calibration every k frames or t seconds with the
// engine of `uscal calibrate` (core/calibration/calibrate.h; the N-wire engine when the
// phantom's pose is known), warm-started from the previous solution. After each
// solve it publishes a LiveCalibrationStatus: coverage per motion, condition number,
// predicted precision and its history, the advice, "good enough".
//
// Threads. The component is driven from its owner's thread (requests, observers). The
// segmentation and the solves run through the JobRunner (RunInBackground), one batch of
// segmentation and one solve at a time: frames that arrive meanwhile queue for the next
// batch and the next solve; none is dropped from the data. Results come back through
// PostToOwner. With InlineJobRunner everything runs at once on the calling thread.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/data/tracked_frame.h"
#include "core/data/tracked_point.h"
#include "core/session/job_runner.h"
#include "core/session/live_frame_segmenter.h"
#include "core/session/live_calibration_machine.h"
#include "core/session/live_calibration_options.h"
#include "core/session/live_calibration_status.h"

namespace uscal {

// All run on the owner's thread; any may be empty.
struct LiveCalibrationEvents {
  std::function<void(LiveState from, LiveInput input, LiveState to)> state_changed;
  std::function<void(const LiveRejection&)> request_rejected;
  // A bad request argument or a failure of the component's own work (the observation file
  // cannot be written): what went wrong and what to do.
  std::function<void(const std::string& message)> error;
  // After every solve, the status() to show.
  std::function<void(const LiveCalibrationStatus& status)> status_changed;
  // Each frame once segmented, in order (a cross-wire frame with its suggestions: it is the
  // one RequestConfirmSuggestion confirms until the next one is segmented).
  std::function<void(const LiveSegmentedFrame& frame)> frame_segmented;
};

class LiveCalibrationComponent {
 public:
  // `runner` must outlive the component.
  explicit LiveCalibrationComponent(JobRunner* runner, LiveCalibrationEvents events = {});
  // Waits for nothing: work under way finishes on its worker and its results are dropped.
  ~LiveCalibrationComponent();
  LiveCalibrationComponent(const LiveCalibrationComponent&) = delete;
  LiveCalibrationComponent& operator=(const LiveCalibrationComponent&) = delete;

  // --- Requests (owner's thread). Each returns false when rejected or invalid. ---
  // Idle or Stopped only; invalid options are refused with the reason (events.error).
  bool RequestSetOptions(const LiveCalibrationOptions& options);
  // A new run: the observations and the status start empty (the observation file, if any,
  // is created anew).
  bool RequestStart();
  // A paired frame (image and ProbeToTracker at its timestamp). Frames must be in time order
  // and of one size.
  bool RequestAddFrame(TrackedFrame frame);
  // Ends the run: the frames taken are segmented and solved once more, then Stopped; the
  // status then holds the final calibration.
  bool RequestStop();
  // Stopped -> Idle: forgets the run.
  bool RequestReset();
  // Cross-wire: the user confirms the suggestion of frame `frame` (its index; nullopt: the
  // newest segmented frame, the one on screen) as an observation. Refused (events.error)
  // when that frame has no suggestion, no probe pose, was confirmed already or is no longer
  // among the last kConfirmableFrames segmented.
  bool RequestConfirmSuggestion(std::optional<long long> frame = std::nullopt);
  static constexpr int kConfirmableFrames = 60;

  // --- What the UI shows. ---
  LiveState state() const { return machine_.state(); }
  const LiveCalibrationStatus& status() const { return status_; }
  const LiveCalibrationOptions& options() const { return options_; }
  const LiveMachine& machine() const { return machine_; }
  // The frames taken so far without their pixels (poses, timestamps) and their lines: what
  // `uscal calibrate --sequence --lines` would read.
  const TrackedSequence& poses() const;
  const LineRecords& lines() const;
  // Wire phantoms: the labelled dots; cross-wire: the confirmed points. What `uscal
  // calibrate --points` would read.
  const TrackedPoints& points() const;

 private:
  struct Run;
  void NewRun();
  void TakeFrame();
  void Segment();
  bool StartSegmenter(const TrackedFrame& first);
  void KeepSegmented(const std::shared_ptr<Run>& run, LiveSegmentedFrame frame, TrackedFrame kept,
                     TrackedPoints dots);
  void FinishSegmentation(std::shared_ptr<Run> run);
  void SolveIfDue();
  void StartSolve();
  void FinishSolve();
  void FinishStopping();

  JobRunner* runner_;
  LiveCalibrationEvents events_;
  LiveCalibrationOptions options_;
  LiveCalibrationStatus status_;
  std::shared_ptr<Run> run_;
  std::optional<TrackedFrame> incoming_;  // the frame of the RequestAddFrame being processed
  LiveMachine machine_;
  std::shared_ptr<LiveCalibrationComponent*> alive_;
};

}  // namespace uscal
