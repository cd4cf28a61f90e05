#pragma once
// The point targets' workflow of the calibration session (cross-wire, three-wire and wire
// phantoms, pointer): points clicked by hand, with its own machine
// (docs/state-machines/PointTargetWorkflow.svg). The first edit takes FramesLoaded to
// FeaturesReady; each is one undoable command and is autosaved. The point-target
// detector's suggestions are computed for every frame in the background, and once enough
// points exist a running calibration after each change (in the background, coalesced)
// gives every point its residual, so a wrong click stands out. An N-wire recording
// (n_wire_session.h) is segmented automatically in the background: its labelled dots become
// the annotations, marked automatic until edited, for the user to review.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_report.h"
#include "core/segmentation/point_target_detector.h"
#include "core/segmentation/wire_segmentation_job.h"
#include "core/session/annotated_points.h"
#include "core/session/annotation_history.h"
#include "core/session/coalesced_job.h"
#include "core/session/session_context.h"

namespace uscal {

class CalibrationStep;

// One annotated point's residual in the running calibration: where it is in the image and
// how far (mm) it lies from where the calibration puts the target.
struct PointResidual {
  int frame = 0;
  std::string label;
  double u = 0, v = 0;
  double residual_mm = 0;
  bool inlier = true;
};

// The calibration recomputed after each change of the annotations, for quality on the fly.
struct RunningCalibration {
  // "RMS 0.62 mm over 40 points", or why there is none ("needs 10 points, has 6").
  std::string status;
  std::optional<CalibrationReport> report;
  std::vector<PointResidual> residuals;  // by frame, as the points

  // A residual this many times the RMS is what a wrong click looks like: the clicks' own
  // spread sets the scale, so there is no threshold in mm to tune.
  static constexpr double kStandsOutFactor = 3;
  // Residuals above this stand out (0 without a calibration).
  double stands_out_above_mm() const { return report ? kStandsOutFactor * report->rms_mm : 0; }
};

class PointTargetWorkflowComponent {
 public:
  PointTargetWorkflowComponent(SessionContext* context, CalibrationStep* calibration);
  PointTargetWorkflowComponent(const PointTargetWorkflowComponent&) = delete;
  PointTargetWorkflowComponent& operator=(const PointTargetWorkflowComponent&) = delete;

  // --- Requests. `label` is the wire's name for wire phantoms and empty otherwise; (u, v)
  // are pixels at sub-pixel precision inside the image.
  bool RequestAnnotate(int frame, double u, double v, const std::string& label);
  // The detector's suggestion for `frame`, on the frame's wire. Refused (error) when the
  // frame has no suggestion (yet).
  bool RequestAcceptSuggestion(int frame);
  // No target visible on `frame`.
  bool RequestSkipFrame(int frame);
  bool RequestClearFrame(int frame);
  bool RequestUndo();
  bool RequestRedo();
  // Wire phantoms: frames from `first_frame` on (to the next range) show wire `wire`.
  bool RequestSetWire(int first_frame, const std::string& wire);
  // The annotated points with their poses as the points CSV (docs/formats.md 2.1), atomically.
  bool RequestExportPoints(const std::string& path);
  // Replaces the annotations by a points CSV's rows (of this data: frames and poses must
  // match the sequence); one undoable command per changed frame.
  bool RequestImportPoints(const std::string& path);
  // The detector that proposes the targets (its shape follows the phantom); the suggestions
  // are searched again. Changes no state: suggestions are not features.
  bool RequestSetSuggestionOptions(const PointTargetDetectorOptions& options);

  // N-wire recordings: stops the automatic segmentation (the frames stay as they are).
  bool RequestCancelSegmentation();

  // --- What the UI shows. ---
  const WorkflowMachine& machine() const { return machine_; }
  // The automatic segmentation (N-wire recordings only): whether it runs, and what it found
  // on `frame` ("ok: 9 dots, ..." or why not, "no_pattern: 12 candidates, 5 triplets"; empty
  // before it has run).
  bool segmentation_busy() const { return segmentation_job_.busy(); }
  // An N-wire recording whose dots the segmentation finds (then there are no suggestions:
  // every dot is found already).
  bool SegmentsAutomatically() const;
  std::string SegmentationOf(int frame) const;
  // "190 frames: 190 segmented, 0 not", or empty before it has run.
  const std::string& segmentation_summary() const { return segmentation_summary_; }
  WorkflowMachine& machine() { return machine_; }
  // The wires a dot may lie on (wire phantoms; empty otherwise).
  std::vector<std::string> WireNames() const;
  // The detector's best candidate on `frame` (nullopt: none, or not computed yet).
  std::optional<PointTargetCandidate> Suggestion(int frame) const;
  // Frames whose suggestion has been computed (all of them once the batch has finished).
  int suggested_frame_count() const { return suggested_frames_; }
  // The suggestions' detector options for the session's phantom (a cross-wire's crossing is
  // found as a cross, every other target as a dot).
  PointTargetDetectorOptions point_detector_options() const;
  bool CanUndo() const { return context_->document.annotation_history.CanUndo(); }
  bool CanRedo() const { return context_->document.annotation_history.CanRedo(); }
  // The frame the last edit, undo or redo changed (-1 before any).
  int last_edited_frame() const { return last_edited_frame_; }
  AnnotationProgress Progress() const {
    return ProgressOf(context_->document.annotations, context_->frame_count());
  }
  // What a calibration (or an export) of the annotations uses.
  AnnotatedTrackedPoints AnnotatedPoints() const;
  const RunningCalibration& running_calibration() const { return running_; }
  bool running_calibration_busy() const { return running_job_.busy(); }
  // The running calibration needs at least this many points: with fewer, the fit follows
  // every click and a wrong one would not stand out.
  static constexpr int kMinRunningCalibrationPoints = 10;

  // --- For the shell. ---
  bool HasFeatures() const { return Progress().points > 0; }
  // New data: no edit yet, no running calibration.
  void ResetForNewData();
  // The suggestions are searched again (new data, ROI, phantom).
  void StartSuggestions();
  // N-wire recordings: the automatic segmentation runs (new data, a new definition); the first
  // run's dots fill the frames with nothing yet and frames it rejects are skipped.
  void StartSegmentation();
  // The annotations or what their calibration uses changed: the running calibration is
  // scheduled, then the document is saved and the observers told.
  void AnnotationsChanged();

 private:
  std::vector<WorkflowMachine::Transition> Table();
  // Argument checks of the annotation requests; false after Fail().
  bool CheckFrame(int frame);
  bool CheckLabel(const std::string& label);
  // Applies one edit as an undoable command (when the machines accept kRequestAnnotate).
  bool Edit(int frame, const FrameAnnotation& after, const std::function<bool()>& valid);
  FrameAnnotation AnnotationOf(int frame) const;
  void ScheduleRunningCalibration();
  // The first segmentation of the recording becomes the annotations (frames without any
  // yet and untouched by the history, so undo stays consistent).
  void ApplySegmentation(const WireSegmentationJobReport& report);

  SessionContext* context_;
  CalibrationStep* calibration_;
  CoalescedJob suggestion_job_;
  CoalescedJob running_job_;
  CoalescedJob segmentation_job_;
  std::vector<std::string> segmentation_reports_;  // by frame, WireSegmentation::BriefReport
  std::string segmentation_summary_;
  uint64_t segmentation_request_ = 0;
  WorkflowMachine machine_;
  int last_edited_frame_ = -1;
  std::vector<std::optional<PointTargetCandidate>> suggestions_;  // by frame
  int suggested_frames_ = 0;
  RunningCalibration running_;
  // Counts requests for suggestions: only the newest one's result is kept.
  uint64_t suggestion_request_ = 0;
};

}  // namespace uscal
