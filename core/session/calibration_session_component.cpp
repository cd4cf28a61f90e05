#include "core/session/calibration_session_component.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <utility>

#include "core/calibration/calibrate.h"
#include "core/io/igstk_xml.h"
#include "core/io/itk_tfm.h"
#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/segmentation/line_detector.h"
#include "core/session/session_file.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

struct CalibrationSessionComponent::Loaded {
  DataSource source;
  TrackedSequence sequence;
  std::optional<SimulationTruth> truth;
};

namespace {

using S = SessionState;
using I = SessionInput;

// States in which a new data source may be loaded (or a session opened): all but the busy ones.
constexpr S kIdleStates[] = {S::kNoData, S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated,
                             S::kExported};
// States with frames and no job running.
constexpr S kDataStates[] = {S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported};
// States with features (a settings change invalidates them).
constexpr S kFeatureStates[] = {S::kFeaturesReady, S::kCalibrated, S::kExported};
// States with a calibration.
constexpr S kResultStates[] = {S::kCalibrated, S::kExported};

// The equation family of a phantom (calibration_options.h).
CalibrationMethod MethodFor(SimulatedPhantom phantom) {
  switch (phantom) {
    case SimulatedPhantom::kCrossWire: return CalibrationMethod::kPointTarget;
    case SimulatedPhantom::kPointer:
    case SimulatedPhantom::kPivot: return CalibrationMethod::kPointer;
    case SimulatedPhantom::kThreeWire:
    case SimulatedPhantom::kWire: return CalibrationMethod::kWirePhantom;
    case SimulatedPhantom::kSingleWall:
    case SimulatedPhantom::kCambridge: return CalibrationMethod::kPlane;
  }
  return CalibrationMethod::kPlane;
}

// What a request is, in the words of the buttons.
const char* RequestWords(I input) {
  switch (input) {
    case I::kRequestLoadSimulated: return "Loading the simulated scan";
    case I::kRequestLoadSequence: return "Opening a sequence";
    case I::kRequestOpenSession: return "Opening a session";
    case I::kRequestSetPhantom: return "Changing the phantom";
    case I::kRequestSetRoi: return "Changing the ROI";
    case I::kRequestSetDetectorOptions: return "Changing the line detector settings";
    case I::kRequestSetSampleFrame: return "Choosing the preview frame";
    case I::kRequestDetectLines: return "Detecting lines";
    case I::kRequestToggleFrame: return "Accepting or rejecting a frame";
    case I::kRequestCancel: return "Cancelling";
    case I::kRequestSetCalibrationOptions: return "Changing the calibration settings";
    case I::kRequestCalibrate: return "Calibrating";
    case I::kRequestExport: return "Exporting the calibration";
    case I::kRequestImportCalibration: return "Importing a calibration";
    case I::kRequestAnnotate: return "Annotating";
    case I::kRequestExportPoints: return "Exporting the points";
    case I::kRequestImportPoints: return "Importing points";
    case I::kRequestSetStylusTip: return "Setting the stylus tip";
    default: return nullptr;  // outcomes of jobs, not requests
  }
}

// Why a state refuses requests, and what to do.
const char* StateAdvice(S state, I input, bool point_targets) {
  switch (state) {
    case S::kLoading: return "wait until the data has loaded";
    case S::kDetecting: return "wait for the line detection to finish, or cancel it";
    case S::kCalibrating: return "wait for the calibration to finish, or cancel it";
    case S::kExporting: return "wait until the export has finished";
    case S::kImporting: return "wait until the calibration has been read";
    default: break;
  }
  if (input == I::kRequestCancel) return "nothing is running";
  if (state == S::kNoData) return "load a sequence or the simulated scan first";
  if (state == S::kFramesLoaded && point_targets) {
    return "annotate frames first (click the target, or Enter to accept the suggestion)";
  }
  if (state == S::kFramesLoaded) return "detect the lines first (Detect all)";
  if (state == S::kFeaturesReady && input == I::kRequestExport) return "calibrate first";
  return "this step is not available at this point of the workflow";
}

}  // namespace

std::vector<CalibrationSessionComponent::Machine::Transition>
CalibrationSessionComponent::Table() {
  const auto clear_features = [this] { ClearFeatures(); };
  std::vector<Machine::Transition> table;
  for (S s : kIdleStates) {
    table.push_back({s, I::kRequestLoadSimulated, S::kLoading, nullptr});
    table.push_back({s, I::kRequestLoadSequence, S::kLoading, nullptr});
    table.push_back({s, I::kRequestOpenSession, S::kLoading, nullptr});
  }
  table.push_back({S::kLoading, I::kLoadSucceeded, S::kFramesLoaded, nullptr});
  table.push_back({S::kLoading, I::kLoadFailed, S::kNoData, nullptr});
  for (I setting : {I::kRequestSetPhantom, I::kRequestSetRoi, I::kRequestSetDetectorOptions}) {
    table.push_back({S::kFramesLoaded, setting, S::kFramesLoaded, nullptr});
    // New settings make the detected features stale.
    for (S s : kFeatureStates) table.push_back({s, setting, S::kFramesLoaded, clear_features});
  }
  for (S s : kDataStates) {
    table.push_back({s, I::kRequestSetSampleFrame, s, nullptr});
    table.push_back({s, I::kRequestDetectLines, S::kDetecting, clear_features});
  }
  table.push_back({S::kDetecting, I::kDetectionSucceeded, S::kFeaturesReady, nullptr});
  table.push_back({S::kDetecting, I::kDetectionFailed, S::kFramesLoaded, nullptr});
  table.push_back({S::kDetecting, I::kDetectionCancelled, S::kFramesLoaded, nullptr});
  table.push_back(
      {S::kDetecting, I::kRequestCancel, S::kDetecting, [this] { detection_job_.RequestCancel(); }});
  table.push_back({S::kFramesLoaded, I::kFeaturesRestored, S::kFeaturesReady, nullptr});
  table.push_back({S::kFeaturesReady, I::kRequestToggleFrame, S::kFeaturesReady, nullptr});
  const auto clear_result = [this] { ClearResult(); };
  for (S s : kResultStates) {
    // A new verdict on a frame or new solver settings make the calibration stale.
    table.push_back({s, I::kRequestToggleFrame, S::kFeaturesReady, clear_result});
    table.push_back({s, I::kRequestSetCalibrationOptions, S::kFeaturesReady, clear_result});
  }
  table.push_back({S::kFramesLoaded, I::kRequestSetCalibrationOptions, S::kFramesLoaded, nullptr});
  table.push_back({S::kFeaturesReady, I::kRequestSetCalibrationOptions, S::kFeaturesReady, nullptr});
  for (S s : kFeatureStates) {
    table.push_back({s, I::kRequestCalibrate, S::kCalibrating, clear_result});
  }
  table.push_back({S::kCalibrating, I::kCalibrationSucceeded, S::kCalibrated, nullptr});
  table.push_back({S::kCalibrating, I::kCalibrationFailed, S::kFeaturesReady, nullptr});
  table.push_back({S::kCalibrating, I::kCalibrationCancelled, S::kFeaturesReady, nullptr});
  table.push_back({S::kCalibrating, I::kRequestCancel, S::kCalibrating,
                   [this] { calibration_job_.RequestCancel(); }});
  for (S s : kResultStates) table.push_back({s, I::kRequestExport, S::kExporting, nullptr});
  table.push_back({S::kExporting, I::kExportSucceeded, S::kExported, nullptr});
  table.push_back({S::kExporting, I::kExportFailed, S::kCalibrated, nullptr});
  for (S s : kFeatureStates) {
    table.push_back({s, I::kRequestImportCalibration, S::kImporting, clear_result});
  }
  table.push_back({S::kImporting, I::kImportSucceeded, S::kCalibrated, nullptr});
  table.push_back({S::kImporting, I::kImportFailed, S::kFeaturesReady, nullptr});
  // Clicked points are the features of point targets: the first edit makes them ready, and
  // any edit makes a calibration stale. Exporting them changes nothing.
  for (I edit : {I::kRequestAnnotate, I::kRequestImportPoints}) {
    table.push_back({S::kFramesLoaded, edit, S::kFeaturesReady, nullptr});
    table.push_back({S::kFeaturesReady, edit, S::kFeaturesReady, nullptr});
    for (S s : kResultStates) table.push_back({s, edit, S::kFeaturesReady, clear_result});
  }
  for (S s : kDataStates) table.push_back({s, I::kRequestExportPoints, s, nullptr});
  // The tip may come before the data (a pivot calibration first); a new tip makes a pointer
  // calibration stale.
  for (S s : {S::kNoData, S::kFramesLoaded, S::kFeaturesReady}) {
    table.push_back({s, I::kRequestSetStylusTip, s, nullptr});
  }
  for (S s : kResultStates) {
    table.push_back({s, I::kRequestSetStylusTip, S::kFeaturesReady, clear_result});
  }
  return table;
}

CalibrationSessionComponent::CalibrationSessionComponent(JobRunner* runner, uint64_t sample_seed)
    : runner_(runner),
      machine_("CalibrationSession", S::kNoData,
               {{S::kNoData, "NoData"},
                {S::kLoading, "Loading"},
                {S::kFramesLoaded, "FramesLoaded"},
                {S::kDetecting, "Detecting"},
                {S::kFeaturesReady, "FeaturesReady"},
                {S::kCalibrating, "Calibrating"},
                {S::kCalibrated, "Calibrated"},
                {S::kExporting, "Exporting"},
                {S::kExported, "Exported"},
                {S::kImporting, "Importing"}},
               {{I::kRequestLoadSimulated, "RequestLoadSimulated"},
                {I::kRequestLoadSequence, "RequestLoadSequence"},
                {I::kRequestOpenSession, "RequestOpenSession"},
                {I::kLoadSucceeded, "LoadSucceeded"},
                {I::kLoadFailed, "LoadFailed"},
                {I::kRequestSetPhantom, "RequestSetPhantom"},
                {I::kRequestSetRoi, "RequestSetRoi"},
                {I::kRequestSetDetectorOptions, "RequestSetDetectorOptions"},
                {I::kRequestSetSampleFrame, "RequestSetSampleFrame"},
                {I::kRequestDetectLines, "RequestDetectLines"},
                {I::kDetectionSucceeded, "DetectionSucceeded"},
                {I::kDetectionFailed, "DetectionFailed"},
                {I::kDetectionCancelled, "DetectionCancelled"},
                {I::kFeaturesRestored, "FeaturesRestored"},
                {I::kRequestToggleFrame, "RequestToggleFrame"},
                {I::kRequestCancel, "RequestCancel"},
                {I::kRequestSetCalibrationOptions, "RequestSetCalibrationOptions"},
                {I::kRequestCalibrate, "RequestCalibrate"},
                {I::kCalibrationSucceeded, "CalibrationSucceeded"},
                {I::kCalibrationFailed, "CalibrationFailed"},
                {I::kCalibrationCancelled, "CalibrationCancelled"},
                {I::kRequestExport, "RequestExport"},
                {I::kExportSucceeded, "ExportSucceeded"},
                {I::kExportFailed, "ExportFailed"},
                {I::kRequestImportCalibration, "RequestImportCalibration"},
                {I::kImportSucceeded, "ImportSucceeded"},
                {I::kImportFailed, "ImportFailed"},
                {I::kRequestAnnotate, "RequestAnnotate"},
                {I::kRequestExportPoints, "RequestExportPoints"},
                {I::kRequestImportPoints, "RequestImportPoints"},
                {I::kRequestSetStylusTip, "RequestSetStylusTip"}},
               Table()),
      load_job_("LoadJob", runner),
      detection_job_("DetectionJob", runner),
      calibration_job_("CalibrationJob", runner),
      suggestion_job_("SuggestionJob", runner, /*cancel_running=*/true),
      running_job_("RunningCalibrationJob", runner, /*cancel_running=*/false),
      sample_random_(sample_seed) {
  machine_.SetTransitionObserver([this](S from, I input, S to) {
    if (events_.state_changed) events_.state_changed(from, input, to);
  });
  machine_.SetRejectionObserver([this](S state, I input) {
    if (events_.request_rejected) {
      events_.request_rejected({state, input, RejectionAdvice(state, input, annotating())});
    }
  });
  const auto forward_progress = [this](const JobProgress& progress) {
    if (events_.progress) events_.progress(progress);
  };
  load_job_.SetProgressObserver(forward_progress);
  detection_job_.SetProgressObserver(forward_progress);
  calibration_job_.SetProgressObserver(forward_progress);
  suggestion_job_.SetProgressObserver(forward_progress);
}

std::string CalibrationSessionComponent::RejectionAdvice(SessionState state, SessionInput input,
                                                         bool point_targets) {
  const char* words = RequestWords(input);
  const std::string what = words != nullptr ? words : "This step";
  return what + " is not possible now: " + StateAdvice(state, input, point_targets) + ".";
}

void CalibrationSessionComponent::SetAutosavePath(const std::string& path) {
  autosave_path_ = path;
  if (sequence_) Changed();
}

bool CalibrationSessionComponent::Fail(const std::string& message) {
  last_error_ = message;
  LogWarning("CalibrationSession: " + message);
  if (events_.error) events_.error(message);
  return false;
}

void CalibrationSessionComponent::Changed() {
  document_.state = machine_.StateName(machine_.state());
  if (!autosave_path_.empty()) {
    try {
      WriteSessionFile(document_, autosave_path_);
    } catch (const InputError& e) {
      Fail(std::string("the session could not be saved: ") + e.what() +
           " (choose another session file with Save As)");
    }
  }
  if (events_.document_changed) events_.document_changed();
}

// --- Loading ---------------------------------------------------------------------------

bool CalibrationSessionComponent::RequestLoadSimulated(const SimulationOptions& options) {
  std::string why;
  if (machine_.Accepts(I::kRequestLoadSimulated) && !options.IsValid(&why)) {
    return Fail("the simulation settings are not valid: " + why);
  }
  if (!machine_.Process(I::kRequestLoadSimulated)) return false;
  DataSource source;
  source.kind = DataSourceKind::kSimulated;
  source.simulation = options;
  pending_restore_.reset();
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestLoadSequence(const std::string& path,
                                                      SimulatedPhantom phantom) {
  if (!machine_.Process(I::kRequestLoadSequence)) return false;
  DataSource source;
  source.kind = DataSourceKind::kSequenceFile;
  source.sequence_path = path;
  pending_restore_.reset();
  load_phantom_ = phantom;
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestOpenSession(const std::string& path) {
  if (!machine_.Accepts(I::kRequestOpenSession)) return machine_.Process(I::kRequestOpenSession);
  SessionDocument restored;
  try {
    restored = ReadSessionFile(path);
  } catch (const InputError& e) {
    return Fail(std::string("the session could not be opened: ") + e.what());
  }
  machine_.Process(I::kRequestOpenSession);
  const DataSource source = restored.source;
  load_phantom_ = restored.phantom;
  pending_restore_ = std::move(restored);
  StartLoad(source);
  return true;
}

void CalibrationSessionComponent::StartLoad(const DataSource& source) {
  if (source.kind == DataSourceKind::kSimulated) load_phantom_ = source.simulation.phantom;
  auto loaded = std::make_shared<Loaded>();
  loaded->source = source;
  loaded_ = loaded;
  load_job_.RequestStart(
      [loaded](JobControl* control) {
        if (loaded->source.kind == DataSourceKind::kSimulated) {
          SimulatedScan scan = Simulate(loaded->source.simulation, control);
          if (Cancelled(control)) return JobOutcome::Cancelled();
          loaded->sequence = std::move(scan.sequence);
          loaded->truth = std::move(scan.truth);
        } else {
          ReportProgress(control, "reading " + loaded->source.sequence_path, 0, 0);
          loaded->sequence = ReadSequenceMetafile(loaded->source.sequence_path);
        }
        const std::string name = loaded->source.Description();
        if (!loaded->sequence.has_images()) {
          return JobOutcome::Failed(name +
                                    ": the sequence has no images (a tracker-only file); open "
                                    "a recording with B-scans");
        }
        if (loaded->sequence.frames.empty()) {
          return JobOutcome::Failed(name + ": the sequence has no frames");
        }
        return JobOutcome::Succeeded();
      },
      [this](const JobOutcome& outcome) { FinishLoad(outcome); });
}

void CalibrationSessionComponent::FinishLoad(const JobOutcome& outcome) {
  std::shared_ptr<Loaded> loaded = std::move(loaded_);
  if (outcome.kind != JobOutcome::Kind::kSucceeded) {
    sequence_.reset();
    truth_.reset();
    detections_.clear();
    pending_restore_.reset();
    machine_.Process(I::kLoadFailed);
    Fail("loading failed: " + outcome.message);
    return;
  }
  sequence_ = std::make_shared<const TrackedSequence>(std::move(loaded->sequence));
  truth_ = std::move(loaded->truth);
  detections_.clear();
  ++data_generation_;
  history_.Clear();
  last_edited_frame_ = -1;
  running_ = RunningCalibration();
  // A new data source starts a new document; the detector's parameters carry over.
  SessionDocument document;
  document.source = loaded->source;
  document.phantom = load_phantom_;
  document.line_detector = document_.line_detector;
  document.calibration.ransac.max_error = DefaultRansacThreshold(MethodFor(load_phantom_));
  document.tip_in_stylus = document_.tip_in_stylus;
  if (pending_restore_) document = std::move(*pending_restore_);
  pending_restore_.reset();
  if (!document.roi || !document.roi->ToRegion().FitsInImage(sequence_->width, sequence_->height)) {
    document.roi = RoiShape::DefaultFor(sequence_->width, sequence_->height);
  }
  if (document.sample_frame >= frame_count()) document.sample_frame = 0;
  const bool has_lines = RestoredLinesFit(document);
  if (!document.annotations.empty() && document.annotations.rbegin()->first >= frame_count()) {
    Fail("the session's annotations refer to frame " +
         std::to_string(document.annotations.rbegin()->first) + " but the data has " +
         std::to_string(frame_count()) + " frames; annotate again");
    document.annotations.clear();
  }
  const bool has_features = has_lines || ProgressOf(document.annotations, frame_count()).points > 0;
  // A restored session that had a calibration gets it again by calibrating the same
  // features with the same options (and seed): the same result, with its full report.
  const bool had_result = document.result.has_value();
  document_ = std::move(document);
  machine_.Process(I::kLoadSucceeded);
  if (has_features) machine_.Process(I::kFeaturesRestored);
  StartSuggestions();
  AnnotationsChanged();
  if (has_features && had_result) RequestCalibrate();
}

bool CalibrationSessionComponent::RestoredLinesFit(SessionDocument& document) {
  if (document.lines.empty()) return false;
  for (const LineRecord& record : document.lines) {
    if (record.frame >= frame_count()) {
      document.lines.clear();
      document.accepted_by_hand.clear();
      Fail("the session's lines refer to frame " + std::to_string(record.frame) +
           " but the data has " + std::to_string(frame_count()) +
           " frames; detect the lines again");
      return false;
    }
  }
  return true;
}

// --- Settings ----------------------------------------------------------------------------

bool CalibrationSessionComponent::RequestSetPhantom(SimulatedPhantom phantom) {
  if (!machine_.Process(I::kRequestSetPhantom)) return false;
  document_.phantom = phantom;
  // The RANSAC threshold follows the residual's dimension (calibration_options.h).
  document_.calibration.ransac.max_error = DefaultRansacThreshold(MethodFor(phantom));
  KeepAnnotatedFeatures();
  if (suggested_frames_ == 0) StartSuggestions();
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetRoi(RoiShape roi) {
  if (machine_.Accepts(I::kRequestSetRoi)) {
    std::string why;
    if (!roi.IsValid(&why)) return Fail(why);
    if (!roi.ToRegion().FitsInImage(sequence_->width, sequence_->height)) {
      return Fail("the ROI must lie inside the " + std::to_string(sequence_->width) + " x " +
                  std::to_string(sequence_->height) + " image");
    }
  }
  if (!machine_.Process(I::kRequestSetRoi)) return false;
  document_.roi = std::move(roi);
  KeepAnnotatedFeatures();
  StartSuggestions();  // the suggestions are searched inside the ROI
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestSetDetectorOptions(const LineDetectorOptions& options) {
  if (machine_.Accepts(I::kRequestSetDetectorOptions)) {
    LineDetectorOptions with_roi = options;
    with_roi.roi = document_.roi->ToRegion();
    std::string why;
    if (!with_roi.IsValid(&why)) return Fail("line detector: " + why);
  }
  if (!machine_.Process(I::kRequestSetDetectorOptions)) return false;
  document_.line_detector = options;
  document_.line_detector.roi = RegionOfInterest();
  KeepAnnotatedFeatures();
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestSetSampleFrame(int frame) {
  if (machine_.Accepts(I::kRequestSetSampleFrame) && (frame < 0 || frame >= frame_count())) {
    return Fail("there is no frame " + std::to_string(frame) + " (the data has " +
                std::to_string(frame_count()) + " frames)");
  }
  if (!machine_.Process(I::kRequestSetSampleFrame)) return false;
  document_.sample_frame = frame;
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestRandomSampleFrame() {
  if (!machine_.Accepts(I::kRequestSetSampleFrame)) return machine_.Process(I::kRequestSetSampleFrame);
  std::uniform_int_distribution<int> pick(0, frame_count() - 1);
  return RequestSetSampleFrame(pick(sample_random_));
}

std::optional<LineDetectorOptions> CalibrationSessionComponent::DetectorOptions(
    std::string* why) const {
  if (!document_.roi) {
    *why = "no ROI yet: load data first";
    return std::nullopt;
  }
  LineDetectorOptions options = document_.line_detector;
  options.roi = document_.roi->ToRegion();
  if (!options.IsValid(why)) return std::nullopt;
  return options;
}

std::optional<LineDetection> CalibrationSessionComponent::PreviewDetection(int frame,
                                                                          std::string* why) const {
  if (!sequence_ || frame < 0 || frame >= frame_count()) {
    *why = "no such frame";
    return std::nullopt;
  }
  const auto options = DetectorOptions(why);
  if (!options) return std::nullopt;
  const LineDetector detector(*options, sequence_->width, sequence_->height);
  return detector.Detect(sequence_->frames[frame].image);
}

// --- Detection -----------------------------------------------------------------------------

void CalibrationSessionComponent::ClearFeatures() {
  ClearResult();
  detections_.clear();
  document_.lines.clear();
  document_.accepted_by_hand.clear();
}

bool CalibrationSessionComponent::RequestDetectLines() {
  std::string why;
  std::optional<LineDetectorOptions> options;
  if (machine_.Accepts(I::kRequestDetectLines)) {
    if (annotating()) {
      return Fail(std::string("the ") + PhantomName(document_.phantom) +
                  " phantom's targets are clicked, not detected: annotate the frames "
                  "(Enter accepts a suggestion)");
    }
    options = DetectorOptions(&why);
    if (!options) return Fail("line detector: " + why);
  }
  if (!machine_.Process(I::kRequestDetectLines)) return false;
  auto detected = std::make_shared<std::vector<LineDetection>>();
  std::shared_ptr<const TrackedSequence> sequence = sequence_;
  detection_job_.RequestStart(
      [sequence, options = *options, detected](JobControl* control) {
        const LineDetector detector(options, sequence->width, sequence->height);
        const int64_t total = static_cast<int64_t>(sequence->frames.size());
        detected->reserve(sequence->frames.size());
        for (const TrackedFrame& frame : sequence->frames) {
          if (Cancelled(control)) return JobOutcome::Cancelled();
          detected->push_back(detector.Detect(frame.image));
          ReportProgress(control, "detecting lines", static_cast<int64_t>(detected->size()), total);
        }
        // No line at all is not a result to calibrate from: say what to change.
        for (const LineDetection& detection : *detected) {
          if (detection.accepted) return JobOutcome::Succeeded();
        }
        return JobOutcome::Failed(
            "no frame has an accepted line; check on a few frames that the ROI covers the "
            "plane's echo, then lower T or p, or widen d");
      },
      [this, detected](const JobOutcome& outcome) { FinishDetection(outcome, detected.get()); });
  Changed();
  return true;
}

void CalibrationSessionComponent::FinishDetection(const JobOutcome& outcome,
                                                  std::vector<LineDetection>* detected) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      detections_ = std::move(*detected);
      for (size_t i = 0; i < detections_.size(); ++i) {
        document_.lines.push_back(detections_[i].ToLineRecord(static_cast<int>(i)));
      }
      machine_.Process(I::kDetectionSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: machine_.Process(I::kDetectionCancelled); break;
    case JobOutcome::Kind::kFailed:
      machine_.Process(I::kDetectionFailed);
      Fail("line detection failed: " + outcome.message);
      break;
  }
  Changed();
}

bool CalibrationSessionComponent::RequestToggleFrame(int frame) {
  if (machine_.Accepts(I::kRequestToggleFrame)) {
    if (frame < 0 || frame >= static_cast<int>(document_.lines.size())) {
      return Fail("there is no frame " + std::to_string(frame) + " to accept or reject");
    }
    const LineRecord& record = document_.lines[frame];
    if (!document_.FrameAccepted(record) && !record.has_line) {
      return Fail("frame " + std::to_string(frame) + " has no line (" + record.reason +
                  "), so it cannot be accepted; adjust the ROI or the detector settings");
    }
  }
  if (!machine_.Process(I::kRequestToggleFrame)) return false;
  const LineRecord& record = document_.lines[frame];
  const bool accepted = !document_.FrameAccepted(record);
  if (accepted == record.accepted) {
    document_.accepted_by_hand.erase(frame);  // back to the detector's verdict
  } else {
    document_.accepted_by_hand[frame] = accepted;
  }
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestCancel() { return machine_.Process(I::kRequestCancel); }

// --- Calibration ---------------------------------------------------------------------------


CalibrationOptions CalibrationSessionComponent::EffectiveCalibrationOptions() const {
  CalibrationOptions options = document_.calibration;
  options.method = MethodFor(document_.phantom);
  options.phantom_name = PhantomName(document_.phantom);
  options.source = document_.source.Description();
  if (sequence_) {
    options.image_width = sequence_->width;
    options.image_height = sequence_->height;
  }
  return options;
}

CalibrationScene CalibrationSessionComponent::Scene() const {
  if (!sequence_ || !document_.result) return {};
  std::optional<Eigen::Matrix4d> phantom_from_tracker;
  if (report_ && report_->has_phantom_pose && !report_->reference_is_phantom_sensor) {
    phantom_from_tracker = report_->phantom_from_reference;
  }
  return BuildPlaneScene(*sequence_, document_.EffectiveLines(),
                         ProbeFromImage::FromAffine(document_.result->probe_from_image.topRows<3>()),
                         phantom_from_tracker);
}

void CalibrationSessionComponent::ClearResult() {
  report_.reset();
  document_.result.reset();
}

bool CalibrationSessionComponent::RequestSetCalibrationOptions(const CalibrationOptions& options) {
  if (machine_.Accepts(I::kRequestSetCalibrationOptions)) {
    CalibrationOptions effective = options;
    effective.method = MethodFor(document_.phantom);
    std::string why;
    if (!effective.IsValid(&why)) return Fail("calibration settings: " + why);
  }
  if (!machine_.Process(I::kRequestSetCalibrationOptions)) return false;
  document_.calibration = options;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestCalibrate() {
  CalibrationData data;
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (machine_.Accepts(I::kRequestCalibrate)) {
    std::string why;
    if (!CalibrationInput(&data, &why)) return Fail(why);
  }
  if (!machine_.Process(I::kRequestCalibrate)) return false;
  auto report = std::make_shared<CalibrationReport>();
  calibration_job_.RequestStart(
      [data = std::move(data), options, report](JobControl* control) {
        *report = Calibrate(data, options, control);
        return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
      },
      [this, report](const JobOutcome& outcome) { FinishCalibration(outcome, report.get()); });
  Changed();
  return true;
}

void CalibrationSessionComponent::FinishCalibration(const JobOutcome& outcome,
                                                    CalibrationReport* report) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      report_ = std::move(*report);
      document_.result = SessionCalibration{report_->probe_from_image.Matrix4(), report_->rms_mm, ""};
      machine_.Process(I::kCalibrationSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: machine_.Process(I::kCalibrationCancelled); break;
    case JobOutcome::Kind::kFailed:
      machine_.Process(I::kCalibrationFailed);
      Fail("calibration failed: " + outcome.message);
      break;
  }
  Changed();
}

// --- Export and import -----------------------------------------------------------------

namespace {

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// probe_from_image and its error from any of the three calibration files.
SessionCalibration ReadCalibrationFile(const std::string& path) {
  SessionCalibration calibration;
  calibration.imported_from = path;
  if (EndsWith(path, ".tfm")) {
    calibration.probe_from_image.topRows<3>() = ReadItkTfm(path);
    return calibration;
  }
  const std::string text = ReadWholeFile(path);
  if (text.find("precomputed_transform") != std::string::npos ||
      text.find("PRECOMPUTED_TRANSFORM") != std::string::npos) {
    const PrecomputedTransform transform = ParsePrecomputedTransformXml(text, path);
    if (transform.kind != PrecomputedTransform::kAffine) {
      ThrowInputError(path, 0, "a rigid transform has no pixel scales: an ultrasound calibration "
                               "is affine (12 numbers)");
    }
    calibration.probe_from_image.topRows<3>() = transform.affine;
    calibration.rms_mm = transform.estimation_error;
    return calibration;
  }
  const PlusTransformElement element = ParsePlusTransformXml(text, path);
  calibration.probe_from_image = element.matrix;
  calibration.rms_mm = element.error_mm;
  return calibration;
}

}  // namespace

bool CalibrationSessionComponent::RequestExport(const std::string& path,
                                                CalibrationFileFormat format) {
  if (!machine_.Process(I::kRequestExport)) return false;
  const SessionCalibration& result = *document_.result;
  const ProbeFromImage probe_from_image = ProbeFromImage::FromAffine(result.probe_from_image.topRows<3>());
  try {
    switch (format) {
      case CalibrationFileFormat::kIgstkXml:
        WriteCalibrationXml(probe_from_image, result.rms_mm,
                            "uscal " + std::string(PhantomName(document_.phantom)) +
                                " calibration, probe_from_image (pixel -> mm) of " +
                                document_.source.Description(),
                            path);
        break;
      case CalibrationFileFormat::kPlusTransform: {
        PlusTransformElement element;
        element.matrix = result.probe_from_image;
        element.error_mm = result.rms_mm;
        const std::time_t now = std::time(nullptr);
        element.date = PlusDate(*std::localtime(&now));
        WritePlusTransformXml(element, path);
        break;
      }
      case CalibrationFileFormat::kItkTfm: WriteItkTfm(probe_from_image.Affine(), path); break;
    }
  } catch (const InputError& e) {
    machine_.Process(I::kExportFailed);
    return Fail(std::string("export failed: ") + e.what() + " (choose another folder or name)");
  }
  document_.exported_path = path;
  machine_.Process(I::kExportSucceeded);
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestImportCalibration(const std::string& path) {
  if (!machine_.Process(I::kRequestImportCalibration)) return false;
  SessionCalibration imported;
  try {
    imported = ReadCalibrationFile(path);
  } catch (const InputError& e) {
    machine_.Process(I::kImportFailed);
    Changed();
    return Fail(std::string("import failed: ") + e.what());
  }
  document_.result = imported;
  machine_.Process(I::kImportSucceeded);
  Changed();
  return true;
}

// --- Point targets: annotation ------------------------------------------------------------

bool CalibrationSessionComponent::IsAnnotatedPhantom(SimulatedPhantom phantom) {
  return MethodFor(phantom) != CalibrationMethod::kPlane;
}

namespace {

// The wire phantom's definition: the simulation's, or the built-in three-wire phantom.
std::optional<PhantomDefinition> WirePhantomOf(const SessionDocument& document) {
  if (MethodFor(document.phantom) != CalibrationMethod::kWirePhantom) return std::nullopt;
  if (document.source.kind == DataSourceKind::kSimulated) return document.source.simulation.phantom_definition;
  if (document.phantom == SimulatedPhantom::kThreeWire) return BuiltInThreeWirePhantom();
  return std::nullopt;
}

}  // namespace

std::vector<std::string> CalibrationSessionComponent::WireNames() const {
  std::vector<std::string> names;
  if (const auto phantom = WirePhantomOf(document_)) {
    for (const Wire& wire : phantom->wires) names.push_back(wire.name);
  }
  return names;
}

std::optional<PointTargetCandidate> CalibrationSessionComponent::Suggestion(int frame) const {
  if (frame < 0 || frame >= static_cast<int>(suggestions_.size())) return std::nullopt;
  return suggestions_[frame];
}

AnnotatedTrackedPoints CalibrationSessionComponent::AnnotatedPoints() const {
  if (!sequence_) return {};
  const bool pointer = MethodFor(document_.phantom) == CalibrationMethod::kPointer;
  return TrackedPointsFromAnnotations(*sequence_, document_.annotations,
                                      pointer ? document_.tip_in_stylus : std::nullopt);
}

bool CalibrationSessionComponent::CalibrationInput(CalibrationData* data, std::string* why) const {
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (!options.IsValid(why)) {
    *why = "calibration settings: " + *why;
    return false;
  }
  try {
    if (options.method == CalibrationMethod::kPlane) {
      data->planes = PlaneObservationsFromLines(*sequence_, document_.EffectiveLines(),
                                                "the detected lines");
      return true;
    }
    if (options.method == CalibrationMethod::kPointer && !document_.tip_in_stylus) {
      *why = "the pointer method needs the stylus tip (in the Stylus frame): run the pivot "
             "calibration first";
      return false;
    }
    if (options.method == CalibrationMethod::kWirePhantom) {
      const auto phantom = WirePhantomOf(document_);
      if (!phantom) {
        *why = "a wire phantom read from a sequence needs its definition; use the three-wire "
               "phantom or `uscal calibrate --phantom wire --phantom-def`";
        return false;
      }
      data->phantom = *phantom;
    }
    data->points = AnnotatedPoints().points;
  } catch (const InputError& e) {
    *why = e.what();
    return false;
  }
  if (data->points.empty()) {
    *why = "no annotated points yet: click the target on some frames (Enter accepts a suggestion)";
    return false;
  }
  return true;
}

bool CalibrationSessionComponent::CheckFrame(int frame) {
  if (frame >= 0 && frame < frame_count()) return true;
  return Fail("there is no frame " + std::to_string(frame) + " (the data has " +
              std::to_string(frame_count()) + " frames)");
}

bool CalibrationSessionComponent::CheckLabel(const std::string& label) {
  const std::vector<std::string> wires = WireNames();
  if (wires.empty()) {
    if (label.empty()) return true;
    return Fail(std::string("the ") + PhantomName(document_.phantom) +
                " phantom has no wires to label a point with ('" + label + "')");
  }
  for (const std::string& wire : wires) {
    if (wire == label) return true;
  }
  std::string names;
  for (const std::string& wire : wires) names += (names.empty() ? "" : ", ") + wire;
  return Fail(label.empty() ? "choose the wire this dot lies on (" + names + ")"
                            : "'" + label + "' is not a wire of the phantom (" + names + ")");
}

bool CalibrationSessionComponent::Edit(int frame, const FrameAnnotation& after) {
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  history_.Apply(&document_.annotations, frame, after);
  last_edited_frame_ = frame;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestAnnotate(int frame, double u, double v,
                                                  const std::string& label) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame) || !CheckLabel(label)) return false;
  // Pixel centres are at integers, so the image covers [-0.5, width - 0.5).
  if (!std::isfinite(u) || !std::isfinite(v) || u < -0.5 || v < -0.5 ||
      u >= sequence_->width - 0.5 || v >= sequence_->height - 0.5) {
    return Fail("the point (" + std::to_string(u) + ", " + std::to_string(v) +
                ") is outside the image");
  }
  FrameAnnotation after = document_.annotations.count(frame) ? document_.annotations.at(frame)
                                                             : FrameAnnotation();
  after.Place({label, u, v, false});
  return Edit(frame, after);
}

bool CalibrationSessionComponent::RequestAcceptSuggestion(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  const std::optional<PointTargetCandidate> suggestion = Suggestion(frame);
  if (!suggestion) {
    return Fail("frame " + std::to_string(frame) +
                (suggested_frames_ < frame_count() ? " has no suggestion yet (they are being computed)"
                                                   : " has no suggestion: click the target or skip the frame"));
  }
  const std::string label = WireOfFrame(document_.wire_ranges, frame);
  if (!CheckLabel(label)) return false;
  FrameAnnotation after = document_.annotations.count(frame) ? document_.annotations.at(frame)
                                                             : FrameAnnotation();
  after.Place({label, suggestion->u, suggestion->v, true});
  return Edit(frame, after);
}

bool CalibrationSessionComponent::RequestSkipFrame(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  FrameAnnotation skipped;
  skipped.skipped = true;
  return Edit(frame, skipped);
}

bool CalibrationSessionComponent::RequestClearFrame(int frame) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(frame)) return false;
  return Edit(frame, FrameAnnotation());
}

bool CalibrationSessionComponent::RequestUndo() {
  if (machine_.Accepts(I::kRequestAnnotate) && !history_.CanUndo()) return Fail("nothing to undo");
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  last_edited_frame_ = *history_.Undo(&document_.annotations);
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestRedo() {
  if (machine_.Accepts(I::kRequestAnnotate) && !history_.CanRedo()) return Fail("nothing to redo");
  if (!machine_.Process(I::kRequestAnnotate)) return false;
  last_edited_frame_ = *history_.Redo(&document_.annotations);
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetWire(int first_frame, const std::string& wire) {
  if (!machine_.Accepts(I::kRequestAnnotate)) return machine_.Process(I::kRequestAnnotate);
  if (!CheckFrame(first_frame) || !CheckLabel(wire)) return false;
  machine_.Process(I::kRequestAnnotate);
  document_.wire_ranges[first_frame] = wire;
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestExportPoints(const std::string& path) {
  if (!machine_.Process(I::kRequestExportPoints)) return false;
  try {
    WritePointsCsv(AnnotatedPoints().points, path);
  } catch (const InputError& e) {
    return Fail(std::string("exporting the points failed: ") + e.what() +
                " (choose another folder or name)");
  }
  LogInfo("CalibrationSession: points written to " + path);
  return true;
}

bool CalibrationSessionComponent::RequestImportPoints(const std::string& path) {
  FrameAnnotations imported;
  if (machine_.Accepts(I::kRequestImportPoints)) {
    try {
      imported = AnnotationsFromTrackedPoints(ReadPointsCsv(path), *sequence_, path);
    } catch (const InputError& e) {
      return Fail(std::string("importing points failed: ") + e.what());
    }
  }
  if (!machine_.Process(I::kRequestImportPoints)) return false;
  // Every frame the import changes is one command, so undo walks back through them.
  std::vector<int> frames;
  for (const auto& entry : document_.annotations) frames.push_back(entry.first);
  for (const auto& entry : imported) frames.push_back(entry.first);
  for (int frame : frames) {
    const auto it = imported.find(frame);
    history_.Apply(&document_.annotations, frame, it != imported.end() ? it->second : FrameAnnotation());
  }
  last_edited_frame_ = imported.empty() ? -1 : imported.begin()->first;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetStylusTip(const Eigen::Vector3d& tip_in_stylus) {
  if (machine_.Accepts(I::kRequestSetStylusTip) && !tip_in_stylus.allFinite()) {
    return Fail("the stylus tip must be three finite numbers (mm)");
  }
  if (!machine_.Process(I::kRequestSetStylusTip)) return false;
  document_.tip_in_stylus = tip_in_stylus;
  AnnotationsChanged();
  return true;
}

void CalibrationSessionComponent::AnnotationsChanged() {
  ScheduleRunningCalibration();
  Changed();
}

void CalibrationSessionComponent::KeepAnnotatedFeatures() {
  if (annotating() && machine_.state() == S::kFramesLoaded && Progress().points > 0) {
    machine_.Process(I::kFeaturesRestored);
  }
}

PointTargetDetectorOptions CalibrationSessionComponent::point_detector_options() const {
  PointTargetDetectorOptions options = point_detector_options_;
  if (document_.phantom == SimulatedPhantom::kCrossWire) options.shape = PointTargetDetectorOptions::Shape::kCross;
  return options;
}

void CalibrationSessionComponent::StartSuggestions() {
  suggestions_.assign(frame_count(), std::nullopt);
  suggested_frames_ = 0;
  ++suggestion_request_;
  if (!sequence_ || !annotating() || !document_.roi) {
    suggestion_job_.Cancel();
    return;
  }
  suggestion_job_.Request([this] {
    auto found = std::make_shared<std::vector<std::optional<PointTargetCandidate>>>();
    const std::shared_ptr<const TrackedSequence> sequence = sequence_;
    const RegionOfInterest roi = document_.roi->ToRegion();
    const PointTargetDetectorOptions options = point_detector_options();
    const uint64_t request = suggestion_request_;
    BatchJobComponent::Work work = [found, sequence, roi, options](JobControl* control) {
      const PointTargetDetector detector(options);
      const int64_t total = static_cast<int64_t>(sequence->frames.size());
      for (const TrackedFrame& frame : sequence->frames) {
        if (Cancelled(control)) return JobOutcome::Cancelled();
        const std::vector<PointTargetCandidate> candidates = detector.Detect(frame.image, roi);
        found->push_back(candidates.empty() ? std::nullopt : std::optional(candidates.front()));
        ReportProgress(control, "finding suggestions", static_cast<int64_t>(found->size()), total);
      }
      return JobOutcome::Succeeded();
    };
    // A run that finished although a newer request cancelled it searched other data or
    // another ROI: dropped.
    BatchJobComponent::Finish finish = [this, found, request](const JobOutcome& outcome) {
      if (outcome.kind != JobOutcome::Kind::kSucceeded || request != suggestion_request_) return;
      suggestions_ = std::move(*found);
      suggested_frames_ = static_cast<int>(suggestions_.size());
      if (events_.annotation_results_changed) events_.annotation_results_changed();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

void CalibrationSessionComponent::ScheduleRunningCalibration() {
  if (!sequence_ || !annotating()) return;
  const int point_count = Progress().points;
  if (point_count < kMinRunningCalibrationPoints) {
    running_ = RunningCalibration();
    running_.status = "the running calibration starts at " +
                      std::to_string(kMinRunningCalibrationPoints) + " points (" +
                      std::to_string(point_count) + " so far)";
    if (events_.annotation_results_changed) events_.annotation_results_changed();
    return;
  }
  running_job_.Request([this] {
    auto data = std::make_shared<CalibrationData>();
    auto report = std::make_shared<CalibrationReport>();
    std::string why;
    const bool ready = CalibrationInput(data.get(), &why);
    const CalibrationOptions options = EffectiveCalibrationOptions();
    const uint64_t generation = data_generation_;
    BatchJobComponent::Work work = [ready, why, data, options, report](JobControl* control) {
      if (!ready) return JobOutcome::Failed(why);
      *report = Calibrate(*data, options, control);
      return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
    };
    BatchJobComponent::Finish finish = [this, data, report, generation](const JobOutcome& outcome) {
      // Out of date: other data, or undone below the minimum meanwhile (status already set).
      if (generation != data_generation_ || Progress().points < kMinRunningCalibrationPoints) return;
      running_ = RunningCalibration();
      if (outcome.kind != JobOutcome::Kind::kSucceeded) {
        running_.status = "no running calibration: " + outcome.message;
      } else {
        // One residual per observation, and here every observation is one point.
        const TrackedPoints& points = data->points;
        for (size_t i = 0; i < points.size() && i < report->residuals.size(); ++i) {
          running_.residuals.push_back({points[i].frame, points[i].label, points[i].u, points[i].v,
                                        report->residuals[i].residual_mm,
                                        report->residuals[i].inlier});
        }
        char status[96];
        std::snprintf(status, sizeof(status), "RMS %.2f mm over %d points", report->rms_mm,
                      static_cast<int>(points.size()));
        running_.status = status;
        running_.report = std::move(*report);
      }
      if (events_.annotation_results_changed) events_.annotation_results_changed();
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

}  // namespace uscal
