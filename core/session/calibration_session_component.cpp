// The calibration session's core: its state machine (transition table and names), the
// rejection advice, autosave and failure reporting. The requests live by job in
// calibration_session_{loading,detection,calibration,annotation}.cpp.
#include "core/session/calibration_session_component.h"

#include <string>

#include "core/session/session_file.h"
#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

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
    case I::kRequestSetPhantomDefinition: return "Setting the phantom definition";
    case I::kRequestSetSuggestionOptions: return "Changing the suggestions' detector";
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
  table.push_back({S::kDetecting, I::kRequestCancel, S::kDetecting,
                   [this] { detection_job_.RequestCancel(); }});
  table.push_back({S::kFramesLoaded, I::kFeaturesRestored, S::kFeaturesReady, nullptr});
  table.push_back({S::kFeaturesReady, I::kRequestToggleFrame, S::kFeaturesReady, nullptr});
  const auto clear_result = [this] { ClearResult(); };
  for (S s : kResultStates) {
    // A new verdict on a frame or new solver settings make the calibration stale.
    table.push_back({s, I::kRequestToggleFrame, S::kFeaturesReady, clear_result});
    table.push_back({s, I::kRequestSetCalibrationOptions, S::kFeaturesReady, clear_result});
  }
  table.push_back({S::kFramesLoaded, I::kRequestSetCalibrationOptions, S::kFramesLoaded, nullptr});
  table.push_back(
      {S::kFeaturesReady, I::kRequestSetCalibrationOptions, S::kFeaturesReady, nullptr});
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
  // The stylus tip (a pivot calibration) and the phantom's definition may come before the
  // data; a new one makes a calibration that used the old one stale.
  // The suggestions' detector, any time: suggestions are not features.
  table.push_back({S::kNoData, I::kRequestSetSuggestionOptions, S::kNoData, nullptr});
  for (S s : kDataStates) table.push_back({s, I::kRequestSetSuggestionOptions, s, nullptr});
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition}) {
    for (S s : {S::kNoData, S::kFramesLoaded, S::kFeaturesReady}) {
      table.push_back({s, setting, s, nullptr});
    }
    for (S s : kResultStates) table.push_back({s, setting, S::kFeaturesReady, clear_result});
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
                {I::kRequestSetStylusTip, "RequestSetStylusTip"},
                {I::kRequestSetPhantomDefinition, "RequestSetPhantomDefinition"},
                {I::kRequestSetSuggestionOptions, "RequestSetSuggestionOptions"}},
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

}  // namespace uscal
