#pragma once
// The states and inputs of the calibration session's machines (architecture.md, "State
// machines"), what the session tells its observers, and the transitions both workflows
// share. The session is three machines: the shell's (CalibrationSession: no data, loading,
// data loaded) and one per workflow (PlaneWorkflow, PointTargetWorkflow), of which the
// phantom's is active. A request is accepted when every machine that declares its input
// accepts it now; the state the UI sees is the shell's until data is loaded, then the
// active workflow's. docs/state-machines/ has the three diagrams.
#include <functional>
#include <string>
#include <vector>

#include "core/session/job_runner.h"
#include "core/statemachine/state_machine.h"
#include "core/util/job_control.h"

namespace uscal {

// The shell's states.
enum class DataState { kNoData, kLoading, kDataLoaded };

// The workflows' states, and the session's state as the UI sees it (kLoading is the
// shell's; kDetecting is the plane workflow's only).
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
  // A workflow is entered with the loaded data, or with the features it already has (a
  // reopened session, or clicks kept while the phantom changed).
  kDataLoaded,
  kFeaturesLoaded,
  kRequestSetPhantom,
  // The phantom changes to one of the other workflow: the active workflow is left.
  kRequestSetPhantomOfOtherWorkflow,
  kRequestSetRoi,
  kRequestSetDetectorOptions,
  kRequestSetSampleFrame,
  kRequestDetectLines,
  kDetectionSucceeded,
  kDetectionFailed,
  kDetectionCancelled,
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
  // Point targets: any change of the annotations (a click, a suggestion accepted, skip,
  // clear, undo, redo, the wire of a frame range).
  kRequestAnnotate,
  kRequestExportPoints,
  kRequestImportPoints,
  kRequestSetStylusTip,
  // A wire phantom's geometry from a file, for sequences that show a wire phantom.
  kRequestSetPhantomDefinition,
  // The point-target detector behind the suggestions (its dot size, least score, roundness).
  kRequestSetSuggestionOptions,
};
constexpr SessionInput kLastSessionInput = SessionInput::kRequestSetSuggestionOptions;

using ShellMachine = StateMachine<DataState, SessionInput>;
using WorkflowMachine = StateMachine<SessionState, SessionInput>;

// The states a workflow's machine has (the point-target workflow detects nothing).
std::vector<std::pair<SessionState, std::string>> WorkflowStateNames(bool with_detecting);
std::vector<std::pair<SessionInput, std::string>> SessionInputNames();
std::string SessionStateName(SessionState state);
std::string SessionInputName(SessionInput input);
// True for the inputs that are requests (the others are outcomes of jobs and entries).
bool IsRequest(SessionInput input);

// A request the current state does not accept, with what to do instead.
struct SessionRejection {
  SessionState state;
  SessionInput input;
  std::string message;  // "Calibrating is not possible now: detect the lines first."
};

// Advice for a request `input` rejected in `state`, in words; `point_targets`: the
// session's phantom is annotated (its features are clicks, not lines).
std::string RejectionAdvice(SessionState state, SessionInput input, bool point_targets);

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

// What a workflow's table does on its shared transitions.
struct WorkflowActions {
  WorkflowMachine::Action clear_features;  // a settings change or leaving the workflow
  WorkflowMachine::Action clear_result;    // a calibration made stale
  WorkflowMachine::Action cancel_calibration;
};

// The transitions every workflow has: loading new data leaves it, it is entered with data,
// the document's settings, the calibration, its export and import.
std::vector<WorkflowMachine::Transition> SharedWorkflowTransitions(const WorkflowActions& actions);

// States with frames and no job running; with features; with a calibration.
inline constexpr SessionState kIdleDataStates[] = {
    SessionState::kFramesLoaded, SessionState::kFeaturesReady, SessionState::kCalibrated,
    SessionState::kExported};
inline constexpr SessionState kFeatureStates[] = {
    SessionState::kFeaturesReady, SessionState::kCalibrated, SessionState::kExported};
inline constexpr SessionState kResultStates[] = {SessionState::kCalibrated,
                                                 SessionState::kExported};

}  // namespace uscal
