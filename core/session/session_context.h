#pragma once
// What the calibration session's shell and its workflow components share: the document, the
// data, the last calibration's report, the observers, and the three machines, with the one
// way every request goes through them (Request) and every outcome (Process). Not part of the
// session's API: the components hold it, the UI sees the components.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/calibration/calibration_report.h"
#include "core/data/tracked_frame.h"
#include "core/evaluation/n_wire_workflow.h"
#include "core/session/session_document.h"
#include "core/session/session_machine.h"
#include "core/simulation/simulator.h"

namespace uscal {

class SessionContext {
 public:
  explicit SessionContext(JobRunner* runner) : runner(runner) {}
  SessionContext(const SessionContext&) = delete;
  SessionContext& operator=(const SessionContext&) = delete;

  // Set once by the shell and the workflows as they are built.
  void SetMachines(ShellMachine* shell, WorkflowMachine* plane, WorkflowMachine* points);

  // The request pattern, once: a request the machines do not accept now is rejected
  // (logged, observers told, advice given) and nothing changes; one they accept is checked
  // by `valid` (which calls Fail and returns false for a bad argument) and then processed.
  // True when the input was processed: the caller does the request's work.
  bool Request(SessionInput input, const std::function<bool()>& valid = nullptr);
  // An outcome of a job or an entry: processed by the machines that declare it.
  void Process(SessionInput input);
  bool Accepts(SessionInput input) const;

  // The shell's state until data is loaded, then the active workflow's.
  SessionState state() const;
  bool point_targets() const { return !IsPlanePhantom(document.phantom); }
  WorkflowMachine& active() const { return point_targets() ? *points_ : *plane_; }
  const ShellMachine& shell() const { return *shell_; }
  int frame_count() const { return sequence ? static_cast<int>(sequence->frames.size()) : 0; }

  // A calibration made stale: no result, no report.
  void ClearResult() {
    report.reset();
    n_wire_report.reset();
    document.result.reset();
  }
  // New suggestions or a new running calibration.
  void AnnotationResultsChanged() {
    if (events.annotation_results_changed) events.annotation_results_changed();
  }
  // The error event; returns false.
  bool Fail(const std::string& message);
  // The document changed: autosave, then the observers.
  void Changed();
  // A workflow's entries and exits are not reported by themselves: a change of workflow
  // (the phantom's kind) is reported once, from the state before it, by the shell.
  void ReportState(SessionState from, SessionInput input);

  JobRunner* const runner;
  SessionDocument document;
  std::shared_ptr<const TrackedSequence> sequence;
  std::optional<SimulationTruth> truth;
  // The calibration's full report (when the session computed it).
  std::optional<CalibrationReport> report;
  // An N-wire recording's calibration (n_wire_session.h): the method chosen, PLUS's measure
  // on the calibration recording and, with a validation recording, on it.
  std::optional<NWireWorkflowReport> n_wire_report;
  SessionEvents events;
  std::string last_error;
  // Counts loads: a background result computed for older data is dropped.
  uint64_t data_generation = 0;
  std::function<void()> autosave;  // set by the shell
  // What the running calibration uses changed (set by the shell: the point-target
  // workflow reschedules it, then Changed()).
  std::function<void()> calibration_inputs_changed;
  void CalibrationInputsChanged() {
    if (calibration_inputs_changed) return calibration_inputs_changed();
    Changed();
  }

 private:
  void Reject(SessionInput input);
  void Transitioned(SessionInput input);

  ShellMachine* shell_ = nullptr;
  WorkflowMachine* plane_ = nullptr;
  WorkflowMachine* points_ = nullptr;
  SessionState reported_ = SessionState::kNoData;
};

}  // namespace uscal
