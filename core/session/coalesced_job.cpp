#include "core/session/coalesced_job.h"

namespace uscal {

CoalescedJob::CoalescedJob(std::string name, JobRunner* runner, bool cancel_running)
    : job_(std::move(name), runner), cancel_running_(cancel_running) {}

void CoalescedJob::Request(Prepare prepare) {
  if (!job_.busy()) return Start(prepare);
  waiting_ = std::move(prepare);
  if (cancel_running_) job_.RequestCancel();
}

void CoalescedJob::Cancel() {
  waiting_ = nullptr;
  if (job_.busy()) job_.RequestCancel();
}

void CoalescedJob::Start(const Prepare& prepare) {
  auto [work, finish] = prepare();
  job_.RequestStart(std::move(work), [this, finish = std::move(finish)](const JobOutcome& outcome) {
    finish(outcome);
    if (waiting_) {
      const Prepare next = std::move(waiting_);
      waiting_ = nullptr;
      Start(next);
    }
  });
}

}  // namespace uscal
