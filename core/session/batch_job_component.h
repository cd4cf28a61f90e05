#pragma once
// One long job (batch line detection, a calibration) as a component with its own machine
// (architecture.md, "Long jobs" and "State machines"):
//
//   Idle/Succeeded/Failed/Cancelled --RequestStart--> Running
//   Running --RequestCancel--> Cancelling
//   Running/Cancelling --WorkSucceeded--> Succeeded   (a result that arrives after a cancel
//   Running/Cancelling --WorkFailed--> Failed          request is complete, so it is kept)
//   Running/Cancelling --WorkCancelled--> Cancelled
//
// The work runs through a JobRunner (in the background in the GUI), gets a JobControl for
// progress and cancellation, and returns a JobOutcome; the outcome becomes the input that
// ends the attempt. A work function that throws is a failure with the exception's text,
// never an exception escaping into the caller.
#include <functional>
#include <memory>
#include <string>

#include "core/session/job_runner.h"
#include "core/statemachine/state_machine.h"
#include "core/util/job_control.h"

namespace uscal {

enum class JobState { kIdle, kRunning, kCancelling, kSucceeded, kFailed, kCancelled };
enum class JobInput { kRequestStart, kRequestCancel, kWorkSucceeded, kWorkFailed, kWorkCancelled };

struct JobOutcome {
  enum class Kind { kSucceeded, kFailed, kCancelled };
  Kind kind = Kind::kSucceeded;
  std::string message;  // for kFailed: what went wrong and what to do, in words

  static JobOutcome Succeeded() { return {Kind::kSucceeded, ""}; }
  static JobOutcome Failed(std::string why) { return {Kind::kFailed, std::move(why)}; }
  static JobOutcome Cancelled() { return {Kind::kCancelled, "cancelled by the user"}; }
};

class BatchJobComponent {
 public:
  using Machine = StateMachine<JobState, JobInput>;
  // Runs in the background: must use only what it captured, never the component's owner.
  using Work = std::function<JobOutcome(JobControl* control)>;
  // Runs on the owner's thread once the machine has taken the outcome.
  using Finish = std::function<void(const JobOutcome& outcome)>;

  // `name` names the machine in logs and diagrams ("DetectionJob"); `runner` must outlive
  // the component.
  BatchJobComponent(std::string name, JobRunner* runner);
  ~BatchJobComponent();  // asks a running job to stop; its outcome is then dropped
  BatchJobComponent(const BatchJobComponent&) = delete;
  BatchJobComponent& operator=(const BatchJobComponent&) = delete;

  // False (rejected, logged, observers told) when a job is already running.
  bool RequestStart(Work work, Finish finish);
  // False when no job is running.
  bool RequestCancel();

  JobState state() const { return machine_.state(); }
  bool Accepts(JobInput input) const { return machine_.Accepts(input); }
  bool busy() const { return state() == JobState::kRunning || state() == JobState::kCancelling; }
  const JobProgress& progress() const { return progress_; }
  const Machine& machine() const { return machine_; }

  // Observers run on the owner's thread.
  void SetProgressObserver(std::function<void(const JobProgress&)> observer) {
    on_progress_ = std::move(observer);
  }
  void SetStateObserver(std::function<void(JobState)> observer) { on_state_ = std::move(observer); }
  void SetRejectionObserver(Machine::RejectionObserver observer) {
    machine_.SetRejectionObserver(std::move(observer));
  }

 private:
  void StartWork(Work work);
  void CancelWork();
  void Complete(const JobOutcome& outcome);

  JobRunner* runner_;
  Machine machine_;
  Finish finish_;
  std::shared_ptr<JobControl> control_;
  JobProgress progress_;
  std::function<void(const JobProgress&)> on_progress_;
  std::function<void(JobState)> on_state_;
  // Tasks posted to the owner hold a weak copy: a task that arrives after the component
  // was destroyed does nothing.
  std::shared_ptr<BatchJobComponent*> alive_;
};

}  // namespace uscal
