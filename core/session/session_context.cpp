#include "core/session/session_context.h"

#include "core/util/log.h"

namespace uscal {

void SessionContext::SetMachines(ShellMachine* shell, WorkflowMachine* plane,
                                 WorkflowMachine* points) {
  shell_ = shell;
  plane_ = plane;
  points_ = points;
  // Each change is reported once: the shell's own changes of state, and the active
  // workflow's transitions; entering or leaving a workflow is the shell's change (or the
  // phantom's, ReportState), and a setting taken without data is the workflow's.
  shell_->SetTransitionObserver([this](DataState from, SessionInput input, DataState to) {
    if (from != to) Transitioned(input);
  });
  for (WorkflowMachine* machine : {plane_, points_}) {
    machine->SetTransitionObserver([this](SessionState from, SessionInput input, SessionState to) {
      const bool entry_or_exit = from == SessionState::kNoData || to == SessionState::kNoData;
      const bool without_data = from == to && shell_->state() == DataState::kNoData;
      if (!entry_or_exit || without_data) Transitioned(input);
    });
  }
}

bool SessionContext::Accepts(SessionInput input) const {
  const bool shell_declares = shell_->Declares(input);
  const bool workflow_declares = active().Declares(input);
  if (!shell_declares && !workflow_declares) return false;
  return (!shell_declares || shell_->Accepts(input)) &&
         (!workflow_declares || active().Accepts(input));
}

bool SessionContext::Request(SessionInput input, const std::function<bool()>& valid) {
  if (!Accepts(input)) {
    Reject(input);
    return false;
  }
  if (valid && !valid()) return false;
  Process(input);
  return true;
}

void SessionContext::Process(SessionInput input) {
  // The shell first: new data is loading before the workflow is left.
  if (shell_->Declares(input)) shell_->Process(input);
  if (active().Declares(input)) active().Process(input);
}

void SessionContext::Reject(SessionInput input) {
  // The machine that refuses logs it (its history is the record of the session).
  if (shell_->Declares(input) && !shell_->Accepts(input)) {
    shell_->Process(input);
  } else {
    active().Process(input);
  }
  const SessionState now = state();
  if (events.request_rejected) {
    events.request_rejected({now, input, RejectionAdvice(now, input, point_targets())});
  }
}

SessionState SessionContext::state() const {
  switch (shell_->state()) {
    case DataState::kNoData: return SessionState::kNoData;
    case DataState::kLoading: return SessionState::kLoading;
    case DataState::kDataLoaded: return active().state();
  }
  return SessionState::kNoData;
}

void SessionContext::Transitioned(SessionInput input) {
  const SessionState from = reported_;
  reported_ = state();
  if (events.state_changed) events.state_changed(from, input, reported_);
}

void SessionContext::ReportState(SessionState from, SessionInput input) {
  reported_ = from;
  Transitioned(input);
}

bool SessionContext::Fail(const std::string& message) {
  last_error = message;
  LogWarning("CalibrationSession: " + message);
  if (events.error) events.error(message);
  return false;
}

void SessionContext::Changed() {
  document.state = SessionStateName(state());
  if (autosave) autosave();
  if (events.document_changed) events.document_changed();
}

}  // namespace uscal
