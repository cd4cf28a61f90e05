#pragma once
// A JobRunner for tests that lets them stop time between the steps of a job: background
// work and owner tasks wait in queues until the test runs them, so a test can look at a
// component while its job is running, cancel it, or let it finish.
#include <deque>
#include <functional>

#include "core/session/job_runner.h"

namespace uscal::testing {

class SteppedJobRunner : public JobRunner {
 public:
  void RunInBackground(std::function<void()> work) override { work_.push_back(std::move(work)); }
  void PostToOwner(std::function<void()> task) override { owner_.push_back(std::move(task)); }

  // Runs the queued background work, then every owner task it posted.
  void Finish() {
    while (!work_.empty()) {
      auto work = std::move(work_.front());
      work_.pop_front();
      work();
    }
    while (!owner_.empty()) {
      auto task = std::move(owner_.front());
      owner_.pop_front();
      task();
    }
  }
  bool idle() const { return work_.empty() && owner_.empty(); }

 private:
  std::deque<std::function<void()>> work_;
  std::deque<std::function<void()>> owner_;
};

}  // namespace uscal::testing
