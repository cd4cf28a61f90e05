#include "core/session/calibration_session_component.h"

#include <ctime>
#include <utility>

#include "core/calibration/calibrate.h"
#include "core/io/igstk_xml.h"
#include "core/io/itk_tfm.h"
#include "core/io/plus_transform.h"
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
    default: return nullptr;  // outcomes of jobs, not requests
  }
}

// Why a state refuses requests, and what to do.
const char* StateAdvice(S state, I input) {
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
                {I::kImportFailed, "ImportFailed"}},
               Table()),
      load_job_("LoadJob", runner),
      detection_job_("DetectionJob", runner),
      calibration_job_("CalibrationJob", runner),
      sample_random_(sample_seed) {
  machine_.SetTransitionObserver([this](S from, I input, S to) {
    if (events_.state_changed) events_.state_changed(from, input, to);
  });
  machine_.SetRejectionObserver([this](S state, I input) {
    if (events_.request_rejected) {
      events_.request_rejected({state, input, RejectionAdvice(state, input)});
    }
  });
  const auto forward_progress = [this](const JobProgress& progress) {
    if (events_.progress) events_.progress(progress);
  };
  load_job_.SetProgressObserver(forward_progress);
  detection_job_.SetProgressObserver(forward_progress);
  calibration_job_.SetProgressObserver(forward_progress);
}

std::string CalibrationSessionComponent::RejectionAdvice(SessionState state, SessionInput input) {
  const char* words = RequestWords(input);
  const std::string what = words != nullptr ? words : "This step";
  return what + " is not possible now: " + StateAdvice(state, input) + ".";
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
  // A new data source starts a new document; the detector's parameters carry over.
  SessionDocument document;
  document.source = loaded->source;
  document.phantom = load_phantom_;
  document.line_detector = document_.line_detector;
  document.calibration.ransac.max_error = DefaultRansacThreshold(MethodFor(load_phantom_));
  if (pending_restore_) document = std::move(*pending_restore_);
  pending_restore_.reset();
  if (!document.roi || !document.roi->ToRegion().FitsInImage(sequence_->width, sequence_->height)) {
    document.roi = RoiShape::DefaultFor(sequence_->width, sequence_->height);
  }
  if (document.sample_frame >= frame_count()) document.sample_frame = 0;
  const bool has_lines = RestoredLinesFit(document);
  // A restored session that had a calibration gets it again by calibrating the same
  // features with the same options (and seed): the same result, with its full report.
  const bool had_result = document.result.has_value();
  document_ = std::move(document);
  machine_.Process(I::kLoadSucceeded);
  if (has_lines) machine_.Process(I::kFeaturesRestored);
  Changed();
  if (has_lines && had_result) RequestCalibrate();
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
  Changed();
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
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestCalibrate() {
  CalibrationData data;
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (machine_.Accepts(I::kRequestCalibrate)) {
    std::string why;
    if (!options.IsValid(&why)) return Fail("calibration settings: " + why);
    if (options.method != CalibrationMethod::kPlane) {
      return Fail(std::string("the ") + PhantomName(document_.phantom) +
                  " phantom is calibrated from points clicked by hand, which this version of "
                  "uscal-studio cannot annotate yet; use `uscal calibrate --points` or a plane "
                  "phantom (single-wall, cambridge)");
    }
    try {
      data.planes = PlaneObservationsFromLines(*sequence_, document_.EffectiveLines(),
                                               "the detected lines");
    } catch (const InputError& e) {
      return Fail(e.what());
    }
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

}  // namespace uscal
