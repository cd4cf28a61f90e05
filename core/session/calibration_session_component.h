#pragma once
// The calibration session (issue 7): the component behind uscal-studio's workflow, Qt-free,
// with its own state machine (architecture.md, "State machines"). Its public API is
// requests; each becomes an input of the machine, and an input the current state has no
// transition for is rejected, logged and reported to the observers with advice in words.
// Long work (loading or simulating, detecting lines, calibrating) runs as a
// BatchJobComponent through the JobRunner, and its outcome comes back as the input that
// ends the attempt (LoadSucceeded / LoadFailed, ...): a failure is a state, never an
// exception escaping to the caller.
//
//   NoData --RequestLoad*--> Loading --LoadSucceeded--> FramesLoaded --RequestDetectLines-->
//   Detecting --DetectionSucceeded--> FeaturesReady --RequestCalibrate--> Calibrating
//   --CalibrationSucceeded--> Calibrated --RequestExport--> Exporting --ExportSucceeded-->
//   Exported; changing the ROI or detector settings goes back to FramesLoaded, toggling a
//   frame back to FeaturesReady (docs/state-machines/CalibrationSession.svg has them all).
//
// Point-target phantoms (cross-wire, three-wire and wire phantoms, pointer; issue 8) have no
// lines to detect: their features are points clicked by hand (RequestAnnotate and its
// siblings), which take FramesLoaded to FeaturesReady. Each click is autosaved; the
// point-target detector's suggestions are computed for every frame in the background, and
// once enough points exist a running calibration after each change (in the background,
// coalesced) gives every point its residual, so a wrong click stands out.
//
// Every change of the session document is autosaved (when a path is set), atomically, so
// a crash loses nothing; RequestOpenSession restores a saved session to the furthest step
// it had reached. Driven from one thread (the owner's); observers run on it.
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/calibration/calibrate.h"
#include "core/calibration/calibration_report.h"
#include "core/data/tracked_frame.h"
#include "core/io/slicer_scene.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/point_target_detector.h"
#include "core/session/annotated_points.h"
#include "core/session/annotation_history.h"
#include "core/session/batch_job_component.h"
#include "core/session/calibration_scene.h"
#include "core/session/coalesced_job.h"
#include "core/session/job_runner.h"
#include "core/session/session_document.h"
#include "core/simulation/simulator.h"
#include "core/statemachine/state_machine.h"

namespace uscal {

enum class SessionState {
  kNoData,
  kLoading,
  kFramesLoaded,
  kDetecting,
  kFeaturesReady,
  kCalibrating,
  kCalibrated,
  kExporting,
  kExported,
  kImporting,
};

enum class SessionInput {
  kRequestLoadSimulated,
  kRequestLoadSequence,
  kRequestOpenSession,
  kLoadSucceeded,
  kLoadFailed,
  kRequestSetPhantom,
  kRequestSetRoi,
  kRequestSetDetectorOptions,
  kRequestSetSampleFrame,
  kRequestDetectLines,
  kDetectionSucceeded,
  kDetectionFailed,
  kDetectionCancelled,
  kFeaturesRestored,
  kRequestToggleFrame,
  kRequestCancel,
  kRequestSetCalibrationOptions,
  kRequestCalibrate,
  kCalibrationSucceeded,
  kCalibrationFailed,
  kCalibrationCancelled,
  kRequestExport,
  kExportSucceeded,
  kExportFailed,
  kRequestImportCalibration,
  kImportSucceeded,
  kImportFailed,
  // Point targets (issue 8): any change of the annotations (a click, a suggestion accepted,
  // skip, clear, undo, redo, the wire of a frame range).
  kRequestAnnotate,
  kRequestExportPoints,
  kRequestImportPoints,
  kRequestSetStylusTip,
  // A wire phantom's geometry from a file, for sequences that show a wire phantom.
  kRequestSetPhantomDefinition,
  // The point-target detector behind the suggestions (its dot size, least score, roundness).
  kRequestSetSuggestionOptions,
};

// Calibration files the session writes and reads (formats.md 1.2-1.4): IGSTK's
// precomputed_transform XML, PLUS's <Transform From="Image" To="Probe">, ITK's .tfm and .h5
// for 3D Slicer (in a Slicer scene convention, core/io/slicer_scene.h).
enum class CalibrationFileFormat { kIgstkXml, kPlusTransform, kItkTfm, kItkH5 };

// A request the current state does not accept, with what to do instead.
struct SessionRejection {
  SessionState state;
  SessionInput input;
  std::string message;  // "Calibrate is not possible now (FramesLoaded): detect the lines first."
};

struct SessionEvents {
  std::function<void(SessionState from, SessionInput input, SessionState to)> state_changed;
  std::function<void(const SessionRejection&)> request_rejected;
  // A failed attempt or a bad request argument: what went wrong and what to do.
  std::function<void(const std::string& message)> error;
  std::function<void(const JobProgress&)> progress;
  // The document or the results changed (the UI refreshes what it shows).
  std::function<void()> document_changed;
  // New suggestions or a new running calibration (point targets).
  std::function<void()> annotation_results_changed;
};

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

class CalibrationSessionComponent {
 public:
  using Machine = StateMachine<SessionState, SessionInput>;

  // `runner` must outlive the component. `sample_seed` seeds the choice of preview frames.
  explicit CalibrationSessionComponent(JobRunner* runner, uint64_t sample_seed = 1);
  CalibrationSessionComponent(const CalibrationSessionComponent&) = delete;
  CalibrationSessionComponent& operator=(const CalibrationSessionComponent&) = delete;

  void SetEvents(SessionEvents events) { events_ = std::move(events); }
  // Autosave target; empty turns autosave off. Saves at once when data is loaded.
  void SetAutosavePath(const std::string& path);
  const std::string& autosave_path() const { return autosave_path_; }

  // --- Requests. Each returns false when rejected (state unchanged, observers told). ---
  // Simulates a scan in the background (the default data source: no files, no hardware).
  bool RequestLoadSimulated(const SimulationOptions& options);
  // Reads a tracked sequence (.igs.mha/.igs.mhd) showing `phantom`, in the background.
  bool RequestLoadSequence(const std::string& path, SimulatedPhantom phantom);
  // Restores a saved session: its data source is loaded again and every setting, detection,
  // hand toggle and step reached is put back.
  bool RequestOpenSession(const std::string& path);
  bool RequestSetPhantom(SimulatedPhantom phantom);
  // An invalid ROI or one outside the image is refused with an error (nothing changes).
  // By value: observers of the transition may change what a reference would point to (the
  // editor's own shape, reset from the document when the state changes).
  bool RequestSetRoi(RoiShape roi);
  // n, sigma, T, d, p (the roi member is ignored: the session's ROI is used).
  bool RequestSetDetectorOptions(const LineDetectorOptions& options);
  bool RequestSetSampleFrame(int frame);
  // Picks a new preview frame at random (seeded, so a session replays the same choices).
  bool RequestRandomSampleFrame();
  bool RequestDetectLines();
  // Accepts a rejected frame or rejects an accepted one by hand. A frame without a line
  // cannot be accepted.
  bool RequestToggleFrame(int frame);
  // Cancels the running detection (or calibration).
  bool RequestCancel();
  // Solver, RANSAC (threshold, trials, seed), iterations. Method, phantom name and image
  // size come from the session. Invalid options are refused with an error.
  bool RequestSetCalibrationOptions(const CalibrationOptions& options);
  // Calibrates from the accepted features in the background.
  bool RequestCalibrate();
  // Writes the calibration (atomically); a failure returns to Calibrated with an error.
  // `scene` matters for the ITK formats only.
  bool RequestExport(const std::string& path, CalibrationFileFormat format,
                     SlicerScene scene = SlicerScene::kPlus);
  // Reads a calibration (IGSTK or PLUS XML, or ITK .tfm/.txt/.h5, told apart by name and
  // content) to view it (3-D view, parameters) against the session's data; it replaces the
  // session's calibration. A bad file is an error (back to FeaturesReady). A PLUS matrix is
  // straightened (the result's straightening_warning says by how much).
  bool RequestImportCalibration(const std::string& path);
  // --- Point targets (annotation, issue 8). Each edit is one undoable command and is
  // autosaved. `label` is the wire's name for wire phantoms and empty otherwise; (u, v) are
  // pixels at sub-pixel precision inside the image.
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
  // The annotated points with their poses as the points CSV (formats.md 2.1), atomically.
  bool RequestExportPoints(const std::string& path);
  // Replaces the annotations by a points CSV's rows (of this data: frames and poses must
  // match the sequence); one undoable command per changed frame.
  bool RequestImportPoints(const std::string& path);
  // The pointer method's stylus tip (mm, Stylus frame), e.g. from a pivot calibration.
  bool RequestSetStylusTip(const Eigen::Vector3d& tip_in_stylus);
  // The wire phantom's definition (formats.md 2.3) for recorded sequences: read from `path`,
  // kept in the session (not the path alone) and carried over to the next sequence. A
  // simulated scan keeps its own; a malformed file is refused with the file's message.
  bool RequestSetPhantomDefinition(const std::string& path);
  // The detector that proposes the targets (its shape follows the phantom); the suggestions
  // are searched again. Changes no state: suggestions are not features.
  bool RequestSetSuggestionOptions(const PointTargetDetectorOptions& options);


  // --- What the UI shows. ---
  SessionState state() const { return machine_.state(); }
  bool Accepts(SessionInput input) const { return machine_.Accepts(input); }
  const Machine& machine() const { return machine_; }
  const BatchJobComponent& detection_job() const { return detection_job_; }
  const BatchJobComponent& calibration_job() const { return calibration_job_; }
  const SessionDocument& document() const { return document_; }
  // Empty before data is loaded.
  std::shared_ptr<const TrackedSequence> sequence() const { return sequence_; }
  int frame_count() const { return sequence_ ? static_cast<int>(sequence_->frames.size()) : 0; }
  // The simulator's truth when the data is simulated.
  const std::optional<SimulationTruth>& truth() const { return truth_; }
  // The detector's options with the session's ROI; nullopt (and why) when not valid.
  std::optional<LineDetectorOptions> DetectorOptions(std::string* why) const;
  // The detector on one frame with the current settings, for the live overlay (a single
  // frame: milliseconds). nullopt with `why` when settings or frame are not valid.
  std::optional<LineDetection> PreviewDetection(int frame, std::string* why) const;
  // The full detections of the last batch run (scan lines, edges, inliers), by frame;
  // empty when restored from a file or not run.
  const std::vector<LineDetection>& detections() const { return detections_; }
  // The calibration's full report (set in Calibrated and Exported when the session computed it).
  const std::optional<CalibrationReport>& report() const { return report_; }
  // The 3-D view of the current calibration (empty without one).
  CalibrationScene Scene() const;
  // The options a calibration would run with now: the document's, completed by the session.
  CalibrationOptions EffectiveCalibrationOptions() const;
  const std::string& last_error() const { return last_error_; }

  // --- Point targets. ---
  // Cross-wire, three-wire, wire, pointer and pivot: clicked, not detected.
  static bool IsAnnotatedPhantom(SimulatedPhantom phantom);
  bool annotating() const { return IsAnnotatedPhantom(document_.phantom); }
  // The wires a dot may lie on (wire phantoms; empty otherwise).
  std::vector<std::string> WireNames() const;
  // The detector's best candidate on `frame` (nullopt: none, or not computed yet).
  std::optional<PointTargetCandidate> Suggestion(int frame) const;
  // Frames whose suggestion has been computed (all of them once the batch has finished).
  int suggested_frame_count() const { return suggested_frames_; }
  // The suggestions' detector options for the session's phantom (a cross-wire's crossing is
  // found as a cross, every other target as a dot).
  PointTargetDetectorOptions point_detector_options() const;
  bool CanUndo() const { return document_.annotation_history.CanUndo(); }
  bool CanRedo() const { return document_.annotation_history.CanRedo(); }
  // The frame the last edit, undo or redo changed (-1 before any).
  int last_edited_frame() const { return last_edited_frame_; }
  AnnotationProgress Progress() const { return ProgressOf(document_.annotations, frame_count()); }
  // What a calibration (or an export) of the annotations uses.
  AnnotatedTrackedPoints AnnotatedPoints() const;
  const RunningCalibration& running_calibration() const { return running_; }
  bool running_calibration_busy() const { return running_job_.busy(); }
  // The running calibration needs at least this many points: with fewer, the fit follows
  // every click and a wrong one would not stand out.
  static constexpr int kMinRunningCalibrationPoints = 10;

  // Advice for a request `input` rejected in `state`, in words; `point_targets`: the
  // session's phantom is annotated (its features are clicks, not lines).
  static std::string RejectionAdvice(SessionState state, SessionInput input,
                                     bool point_targets = false);

 private:
  using S = SessionState;
  using I = SessionInput;

  // The machine and the steps every request shares (calibration_session_component.cpp).
  std::vector<Machine::Transition> Table();
  bool Fail(const std::string& message);  // error event; returns false
  void Changed();                         // autosave, then document_changed
  // Loading (calibration_session_loading.cpp).
  void StartLoad(const DataSource& source);
  void FinishLoad(const JobOutcome& outcome);
  // False (and an error) when restored lines name frames the data does not have.
  bool RestoredLinesFit(SessionDocument& document);
  // Line detection (calibration_session_detection.cpp).
  void ClearFeatures();
  void FinishDetection(const JobOutcome& outcome, std::vector<LineDetection>* detected);
  // Calibration, export and import (calibration_session_calibration.cpp).
  void ClearResult();
  void FinishCalibration(const JobOutcome& outcome, CalibrationReport* report);
  // What Calibrate() needs for the session's method; false (and why) when not ready.
  bool CalibrationInput(CalibrationData* data, std::string* why) const;
  // Point targets (calibration_session_annotation.cpp).
  // Argument checks of the annotation requests; false after Fail().
  bool CheckFrame(int frame);
  bool CheckLabel(const std::string& label);
  // Applies one edit as an undoable command (when the machine accepts kRequestAnnotate).
  bool Edit(int frame, const FrameAnnotation& after);
  void AnnotationsChanged();  // schedules the running calibration, then Changed()
  // After a settings change sent a point-target session back to FramesLoaded: its clicks
  // are still its features.
  void KeepAnnotatedFeatures();
  void StartSuggestions();
  void ScheduleRunningCalibration();

  JobRunner* runner_;
  Machine machine_;
  BatchJobComponent load_job_;
  BatchJobComponent detection_job_;
  BatchJobComponent calibration_job_;
  CoalescedJob suggestion_job_;
  CoalescedJob running_job_;
  SessionEvents events_;
  std::string autosave_path_;
  std::mt19937_64 sample_random_;

  SessionDocument document_;
  std::shared_ptr<const TrackedSequence> sequence_;
  std::optional<SimulationTruth> truth_;
  std::vector<LineDetection> detections_;
  std::optional<CalibrationReport> report_;
  int last_edited_frame_ = -1;
  std::vector<std::optional<PointTargetCandidate>> suggestions_;  // by frame
  int suggested_frames_ = 0;
  RunningCalibration running_;
  // Counts loads: a background result computed for older data is dropped.
  uint64_t data_generation_ = 0;
  // Counts requests for suggestions: only the newest one's result is kept.
  uint64_t suggestion_request_ = 0;
  // Set by RequestOpenSession: applied once its data source has loaded.
  std::optional<SessionDocument> pending_restore_;
  std::string last_error_;

  // Results of the background jobs, filled by the worker and read on the owner's thread
  // after the job's outcome arrived.
  struct Loaded;
  std::shared_ptr<Loaded> loaded_;
  SimulatedPhantom load_phantom_ = SimulatedPhantom::kCambridge;
};

}  // namespace uscal
