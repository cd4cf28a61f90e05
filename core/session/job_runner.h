#pragma once
// Where a component's long work runs (architecture.md, "Long jobs"). A component is driven
// from one thread, its owner's; heavy work goes to RunInBackground, and everything that
// touches the component again (progress, the outcome) comes back through PostToOwner.
// The CLI and core tests use InlineJobRunner (all on the calling thread); the GUI passes a
// runner that uses a thread pool and queued calls into the GUI thread (ui/qt_job_runner.h).
#include <functional>

namespace uscal {

class JobRunner {
 public:
  virtual ~JobRunner() = default;
  // Runs `work`, possibly on another thread. `work` must not touch its caller's members.
  virtual void RunInBackground(std::function<void()> work) = 0;
  // Runs `task` on the owner's thread; tasks posted from one thread run in order.
  virtual void PostToOwner(std::function<void()> task) = 0;
};

// Everything at once on the calling thread: RunInBackground returns after the work (and
// whatever it posted) has run.
class InlineJobRunner : public JobRunner {
 public:
  void RunInBackground(std::function<void()> work) override { work(); }
  void PostToOwner(std::function<void()> task) override { task(); }
};

}  // namespace uscal
