#pragma once
// A BatchJobComponent whose work computes one report (a pivot calibration, an evaluation):
// the report of the last successful run is kept, a failure keeps its message. The machine is
// the job's (Idle, Running, Cancelling, Succeeded, Failed, Cancelled; batch_job_component.h):
// a component that only runs one kind of job has no states of its own beyond it.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "core/session/batch_job_component.h"

namespace uscal {

template <typename Report>
class ReportJob {
 public:
  // Runs in the background on copies of its inputs; throws InputError or
  // UnidentifiableError on bad input (the job fails with that one line).
  using Compute = std::function<Report(JobControl* control)>;
  // Observers run on the owner's thread. `finished` fires after the report (or the error)
  // is stored, so an observer of it sees the result.
  struct Observers {
    std::function<void(JobState)> state_changed;
    std::function<void(const JobProgress&)> progress;
    std::function<void(const JobOutcome&)> finished;
    std::function<void(const std::string&)> error;     // a failed run or request, in words
    std::function<void(const std::string&)> rejected;  // a request the state does not take
  };

  // `name` names the job's machine in logs ("PivotJob"); `runner` must outlive this.
  ReportJob(std::string name, JobRunner* runner) : job_(std::move(name), runner) {
    job_.SetStateObserver([this](JobState state) {
      if (observers_.state_changed) observers_.state_changed(state);
    });
    job_.SetProgressObserver([this](const JobProgress& progress) {
      if (observers_.progress) observers_.progress(progress);
    });
    job_.SetRejectionObserver([this](JobState state, JobInput input) {
      if (observers_.rejected) {
        observers_.rejected(job_.machine().name() + ": " + job_.machine().InputName(input) +
                            " is not possible in state " + job_.machine().StateName(state) +
                            (job_.busy() ? " (wait for the running job or cancel it)" : ""));
      }
    });
  }

  void SetObservers(Observers observers) { observers_ = std::move(observers); }

  // False (and `rejected`) while a job runs. The previous report is dropped when it starts.
  bool RequestRun(Compute compute) {
    if (job_.Accepts(JobInput::kRequestStart)) report_.reset();
    auto result = std::make_shared<std::optional<Report>>();
    Compute work = std::move(compute);
    return job_.RequestStart(
        [work, result](JobControl* control) {
          Report report = work(control);
          if (control->cancelled()) return JobOutcome::Cancelled();
          *result = std::move(report);
          return JobOutcome::Succeeded();
        },
        [this, result](const JobOutcome& outcome) { Finish(outcome, std::move(*result)); });
  }
  bool RequestCancel() { return job_.RequestCancel(); }

  // A failure outside the job (writing a file): stored and told like a failed run.
  void ReportError(const std::string& message) {
    last_error_ = message;
    if (observers_.error) observers_.error(message);
  }

  JobState state() const { return job_.state(); }
  bool Accepts(JobInput input) const { return job_.Accepts(input); }
  bool busy() const { return job_.busy(); }
  const BatchJobComponent& job() const { return job_; }
  const std::optional<Report>& report() const { return report_; }
  const std::string& last_error() const { return last_error_; }

 private:
  void Finish(const JobOutcome& outcome, std::optional<Report> report) {
    if (outcome.kind == JobOutcome::Kind::kSucceeded) {
      report_ = std::move(report);
      last_error_.clear();
    } else if (outcome.kind == JobOutcome::Kind::kFailed) {
      last_error_ = outcome.message;
    }
    if (observers_.finished) observers_.finished(outcome);
    if (outcome.kind == JobOutcome::Kind::kFailed && observers_.error) {
      observers_.error(outcome.message);
    }
  }

  BatchJobComponent job_;
  Observers observers_;
  std::optional<Report> report_;
  std::string last_error_;
};

}  // namespace uscal
