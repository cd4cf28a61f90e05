#pragma once
// The plane phantoms' workflow of the calibration session (single wall, Cambridge phantom):
// the line detector's settings, the batch line detection, and the accept/reject verdict
// of each frame, with its own machine (docs/state-machines/PlaneWorkflow.svg):
//
//   FramesLoaded --RequestDetectLines--> Detecting --DetectionSucceeded--> FeaturesReady
//   --RequestCalibrate--> Calibrating ... (the calibration's states are shared,
//   session_machine.h); new ROI or detector settings make the lines stale: FramesLoaded.
#include <optional>
#include <string>
#include <vector>

#include "core/segmentation/line_detection.h"
#include "core/session/batch_job_component.h"
#include "core/session/session_context.h"

namespace uscal {

class PlaneWorkflowComponent {
 public:
  PlaneWorkflowComponent(SessionContext* context, WorkflowMachine::Action cancel_calibration);
  PlaneWorkflowComponent(const PlaneWorkflowComponent&) = delete;
  PlaneWorkflowComponent& operator=(const PlaneWorkflowComponent&) = delete;

  // --- Requests. Each returns false when rejected or invalid (observers told). ---
  // n, sigma, T, d, p (the roi member is ignored: the session's ROI is used).
  bool RequestSetDetectorOptions(const LineDetectorOptions& options);
  bool RequestDetectLines();
  // Accepts a rejected frame or rejects an accepted one by hand. A frame without a line
  // cannot be accepted.
  bool RequestToggleFrame(int frame);

  // --- What the UI shows. ---
  const WorkflowMachine& machine() const { return machine_; }
  WorkflowMachine& machine() { return machine_; }
  const BatchJobComponent& detection_job() const { return detection_job_; }
  // The detector's options with the session's ROI; nullopt (and why) when not valid.
  std::optional<LineDetectorOptions> DetectorOptions(std::string* why) const;
  // The detector on one frame with the current settings, for the live overlay (a single
  // frame: milliseconds). nullopt with `why` when settings or frame are not valid.
  std::optional<LineDetection> PreviewDetection(int frame, std::string* why) const;
  // The full detections of the last batch run (scan lines, edges, inliers), by frame;
  // empty when restored from a file or not run.
  const std::vector<LineDetection>& detections() const { return detections_; }

  // --- For the shell. ---
  // The document's lines are this workflow's features.
  bool HasFeatures() const { return !context_->document.lines.empty(); }
  // New data: the last run's detections are of the old.
  void ClearDetections() { detections_.clear(); }

 private:
  std::vector<WorkflowMachine::Transition> Table(WorkflowMachine::Action cancel_calibration);
  void ClearFeatures();
  void FinishDetection(const JobOutcome& outcome, std::vector<LineDetection>* detected);

  SessionContext* context_;
  BatchJobComponent detection_job_;
  WorkflowMachine machine_;
  std::vector<LineDetection> detections_;
};

}  // namespace uscal
