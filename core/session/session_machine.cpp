// Names, rejection advice and the workflows' shared transitions (session_machine.h).
#include "core/session/session_machine.h"

namespace uscal {

namespace {

using S = SessionState;
using I = SessionInput;

const std::vector<std::pair<S, std::string>>& AllStateNames() {
  static const std::vector<std::pair<S, std::string>> names = {
      {S::kNoData, "NoData"},         {S::kLoading, "Loading"},
      {S::kFramesLoaded, "FramesLoaded"}, {S::kDetecting, "Detecting"},
      {S::kFeaturesReady, "FeaturesReady"}, {S::kCalibrating, "Calibrating"},
      {S::kCalibrated, "Calibrated"},  {S::kExporting, "Exporting"},
      {S::kExported, "Exported"},      {S::kImporting, "Importing"}};
  return names;
}

// What a request is, in the words of the buttons.
const char* RequestWords(I input) {
  switch (input) {
    case I::kRequestLoadSimulated: return "Loading the simulated scan";
    case I::kRequestLoadSequence: return "Opening a sequence";
    case I::kRequestOpenSession: return "Opening a session";
    case I::kRequestSetPhantom:
    case I::kRequestSetPhantomOfOtherWorkflow: return "Changing the phantom";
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
    default: return nullptr;  // outcomes of jobs and entries, not requests
  }
}

bool IsPlaneOnly(I input) {
  return input == I::kRequestSetDetectorOptions || input == I::kRequestDetectLines ||
         input == I::kRequestToggleFrame;
}

bool IsPointTargetOnly(I input) {
  return input == I::kRequestAnnotate || input == I::kRequestExportPoints ||
         input == I::kRequestImportPoints;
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
  if (point_targets && IsPlaneOnly(input)) {
    return "this phantom's targets are clicked, not detected: annotate the frames (Enter "
           "accepts a suggestion)";
  }
  if (!point_targets && IsPointTargetOnly(input)) {
    return "a plane phantom's features are the lines the detector finds, not clicks";
  }
  if (state == S::kFramesLoaded && point_targets) {
    return "annotate frames first (click the target, or Enter to accept the suggestion)";
  }
  if (state == S::kFramesLoaded) return "detect the lines first (Detect all)";
  if (state == S::kFeaturesReady && input == I::kRequestExport) return "calibrate first";
  return "this step is not available at this point of the workflow";
}

}  // namespace

std::vector<std::pair<S, std::string>> WorkflowStateNames(bool with_detecting) {
  std::vector<std::pair<S, std::string>> names;
  for (const auto& entry : AllStateNames()) {
    if (entry.first == S::kLoading) continue;  // the shell's
    if (entry.first == S::kDetecting && !with_detecting) continue;
    names.push_back(entry);
  }
  return names;
}

std::vector<std::pair<I, std::string>> SessionInputNames() {
  return {{I::kRequestLoadSimulated, "RequestLoadSimulated"},
          {I::kRequestLoadSequence, "RequestLoadSequence"},
          {I::kRequestOpenSession, "RequestOpenSession"},
          {I::kLoadSucceeded, "LoadSucceeded"},
          {I::kLoadFailed, "LoadFailed"},
          {I::kDataLoaded, "DataLoaded"},
          {I::kFeaturesLoaded, "FeaturesLoaded"},
          {I::kRequestSetPhantom, "RequestSetPhantom"},
          {I::kRequestSetPhantomOfOtherWorkflow, "RequestSetPhantomOfOtherWorkflow"},
          {I::kRequestSetRoi, "RequestSetRoi"},
          {I::kRequestSetDetectorOptions, "RequestSetDetectorOptions"},
          {I::kRequestSetSampleFrame, "RequestSetSampleFrame"},
          {I::kRequestDetectLines, "RequestDetectLines"},
          {I::kDetectionSucceeded, "DetectionSucceeded"},
          {I::kDetectionFailed, "DetectionFailed"},
          {I::kDetectionCancelled, "DetectionCancelled"},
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
          {I::kRequestSetSuggestionOptions, "RequestSetSuggestionOptions"}};
}

std::string SessionStateName(S state) {
  for (const auto& [key, name] : AllStateNames()) {
    if (key == state) return name;
  }
  return "?";
}

std::string SessionInputName(I input) {
  for (const auto& [key, name] : SessionInputNames()) {
    if (key == input) return name;
  }
  return "?";
}

bool IsRequest(I input) { return RequestWords(input) != nullptr; }

std::string RejectionAdvice(S state, I input, bool point_targets) {
  const char* words = RequestWords(input);
  const std::string what = words != nullptr ? words : "This step";
  return what + " is not possible now: " + StateAdvice(state, input, point_targets) + ".";
}

std::vector<WorkflowMachine::Transition> SharedWorkflowTransitions(
    const WorkflowActions& actions) {
  std::vector<WorkflowMachine::Transition> table;
  // New data leaves the workflow (the shell loads it); the loaded data enters one.
  for (I load : {I::kRequestLoadSimulated, I::kRequestLoadSequence, I::kRequestOpenSession}) {
    table.push_back({S::kNoData, load, S::kNoData, nullptr});
    for (S s : kIdleDataStates) table.push_back({s, load, S::kNoData, actions.clear_features});
  }
  table.push_back({S::kNoData, I::kDataLoaded, S::kFramesLoaded, nullptr});
  table.push_back({S::kNoData, I::kFeaturesLoaded, S::kFeaturesReady, nullptr});
  for (S s : kIdleDataStates) {
    table.push_back({s, I::kRequestSetPhantomOfOtherWorkflow, S::kNoData, actions.clear_features});
    table.push_back({s, I::kRequestSetSampleFrame, s, nullptr});
  }
  // The suggestions' detector, any time no job runs: suggestions are not features.
  table.push_back({S::kNoData, I::kRequestSetSuggestionOptions, S::kNoData, nullptr});
  for (S s : kIdleDataStates) table.push_back({s, I::kRequestSetSuggestionOptions, s, nullptr});
  // The stylus tip (a pivot calibration) and the phantom's definition may come before the
  // data; a new one, like new solver settings, makes a calibration that used the old stale.
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition}) {
    table.push_back({S::kNoData, setting, S::kNoData, nullptr});
  }
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition,
                    I::kRequestSetCalibrationOptions}) {
    for (S s : {S::kFramesLoaded, S::kFeaturesReady}) table.push_back({s, setting, s, nullptr});
    for (S s : kResultStates) {
      table.push_back({s, setting, S::kFeaturesReady, actions.clear_result});
    }
  }
  // The calibration, its export and import.
  for (S s : kFeatureStates) {
    table.push_back({s, I::kRequestCalibrate, S::kCalibrating, actions.clear_result});
    table.push_back({s, I::kRequestImportCalibration, S::kImporting, actions.clear_result});
  }
  table.push_back({S::kCalibrating, I::kCalibrationSucceeded, S::kCalibrated, nullptr});
  table.push_back({S::kCalibrating, I::kCalibrationFailed, S::kFeaturesReady, nullptr});
  table.push_back({S::kCalibrating, I::kCalibrationCancelled, S::kFeaturesReady, nullptr});
  table.push_back(
      {S::kCalibrating, I::kRequestCancel, S::kCalibrating, actions.cancel_calibration});
  for (S s : kResultStates) table.push_back({s, I::kRequestExport, S::kExporting, nullptr});
  table.push_back({S::kExporting, I::kExportSucceeded, S::kExported, nullptr});
  table.push_back({S::kExporting, I::kExportFailed, S::kCalibrated, nullptr});
  table.push_back({S::kImporting, I::kImportSucceeded, S::kCalibrated, nullptr});
  table.push_back({S::kImporting, I::kImportFailed, S::kFeaturesReady, nullptr});
  return table;
}

}  // namespace uscal
