#pragma once
// A background job asked to run again whenever its inputs change (the running calibration
// after each click, the suggestions after a new ROI): at most one run going on and one
// request waiting, the newest, so a burst of clicks costs two runs, never a queue of them.
#include <functional>
#include <string>
#include <utility>

#include "core/session/batch_job_component.h"

namespace uscal {

class CoalescedJob {
 public:
  // Called on the owner's thread when a run starts, so the work captures the inputs of that
  // moment, not of the request.
  using Prepare = std::function<std::pair<BatchJobComponent::Work, BatchJobComponent::Finish>()>;

  // `cancel_running`: a new request cancels the run going on (its result is out of date and
  // worthless, like suggestions for an old ROI) instead of letting it finish.
  CoalescedJob(std::string name, JobRunner* runner, bool cancel_running);

  // Runs now, or after the run going on (replacing a request already waiting).
  void Request(Prepare prepare);
  // Drops the waiting request and asks the run going on to stop.
  void Cancel();
  bool busy() const { return job_.busy(); }
  const BatchJobComponent& job() const { return job_; }
  void SetProgressObserver(std::function<void(const JobProgress&)> observer) {
    job_.SetProgressObserver(std::move(observer));
  }

 private:
  void Start(const Prepare& prepare);

  BatchJobComponent job_;
  bool cancel_running_;
  Prepare waiting_;  // empty when nothing waits
};

}  // namespace uscal
