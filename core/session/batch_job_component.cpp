#include "core/session/batch_job_component.h"

#include <exception>

#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

namespace {

using S = JobState;
using I = JobInput;

// Any exception from the work is a failure of the attempt. InputError and
// UnidentifiableError carry their own one-line advice; anything else is a bug, said so.
JobOutcome RunGuarded(const BatchJobComponent::Work& work, JobControl* control) {
  try {
    return work(control);
  } catch (const InputError& e) {
    return JobOutcome::Failed(e.what());
  } catch (const UnidentifiableError& e) {
    return JobOutcome::Failed(e.what());
  } catch (const std::exception& e) {
    Log(LogLevel::kError, std::string("internal error in a background job: ") + e.what());
    return JobOutcome::Failed(std::string("internal error: ") + e.what() +
                              " (please report it with the log)");
  }
}

}  // namespace

BatchJobComponent::BatchJobComponent(std::string name, JobRunner* runner)
    : runner_(runner),
      machine_(std::move(name), S::kIdle,
               {{S::kIdle, "Idle"},
                {S::kRunning, "Running"},
                {S::kCancelling, "Cancelling"},
                {S::kSucceeded, "Succeeded"},
                {S::kFailed, "Failed"},
                {S::kCancelled, "Cancelled"}},
               {{I::kRequestStart, "RequestStart"},
                {I::kRequestCancel, "RequestCancel"},
                {I::kWorkSucceeded, "WorkSucceeded"},
                {I::kWorkFailed, "WorkFailed"},
                {I::kWorkCancelled, "WorkCancelled"}},
               // The work starts after the transition, outside the machine, so that an
               // inline runner's outcome is not queued behind its own start.
               {{S::kIdle, I::kRequestStart, S::kRunning, nullptr},
                {S::kSucceeded, I::kRequestStart, S::kRunning, nullptr},
                {S::kFailed, I::kRequestStart, S::kRunning, nullptr},
                {S::kCancelled, I::kRequestStart, S::kRunning, nullptr},
                {S::kRunning, I::kRequestCancel, S::kCancelling, [this] { CancelWork(); }},
                {S::kRunning, I::kWorkSucceeded, S::kSucceeded, nullptr},
                {S::kRunning, I::kWorkFailed, S::kFailed, nullptr},
                // A controller may stop by itself (its own limit) without a cancel request.
                {S::kRunning, I::kWorkCancelled, S::kCancelled, nullptr},
                {S::kCancelling, I::kWorkSucceeded, S::kSucceeded, nullptr},
                {S::kCancelling, I::kWorkFailed, S::kFailed, nullptr},
                {S::kCancelling, I::kWorkCancelled, S::kCancelled, nullptr}}),
      alive_(std::make_shared<BatchJobComponent*>(this)) {
  machine_.SetTransitionObserver([this](S, I, S to) {
    if (on_state_) on_state_(to);
  });
}

BatchJobComponent::~BatchJobComponent() {
  if (control_) control_->RequestCancel();
}

bool BatchJobComponent::RequestStart(Work work, Finish finish) {
  if (!machine_.Process(I::kRequestStart)) return false;
  finish_ = std::move(finish);
  StartWork(std::move(work));
  return true;
}

bool BatchJobComponent::RequestCancel() { return machine_.Process(I::kRequestCancel); }

void BatchJobComponent::StartWork(Work work) {
  std::weak_ptr<BatchJobComponent*> weak = alive_;
  JobRunner* runner = runner_;
  progress_ = JobProgress{};
  control_ = std::make_shared<JobControl>([weak, runner](const JobProgress& progress) {
    runner->PostToOwner([weak, progress] {
      const auto self = weak.lock();
      if (!self) return;
      (*self)->progress_ = progress;
      if ((*self)->on_progress_) (*self)->on_progress_(progress);
    });
  });
  std::shared_ptr<JobControl> control = control_;
  runner_->RunInBackground([weak, runner, work = std::move(work), control] {
    const JobOutcome outcome = RunGuarded(work, control.get());
    runner->PostToOwner([weak, outcome] {
      const auto self = weak.lock();
      if (self) (*self)->Complete(outcome);
    });
  });
}

void BatchJobComponent::CancelWork() {
  if (control_) control_->RequestCancel();
}

void BatchJobComponent::Complete(const JobOutcome& outcome) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded: machine_.Process(I::kWorkSucceeded); break;
    case JobOutcome::Kind::kFailed: machine_.Process(I::kWorkFailed); break;
    case JobOutcome::Kind::kCancelled: machine_.Process(I::kWorkCancelled); break;
  }
  control_.reset();
  Finish finish = std::move(finish_);
  finish_ = nullptr;
  if (finish) finish(outcome);
}

}  // namespace uscal
