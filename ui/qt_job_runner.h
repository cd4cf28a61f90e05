#pragma once
// The GUI's JobRunner (core/session/job_runner.h): work runs on a thread pool, and
// everything it posts back (progress, the outcome) is delivered as a queued call into the
// thread that owns the runner, the GUI thread. No processEvents() loops, no timers polling.
#include <QObject>
#include <QThreadPool>

#include "core/session/job_runner.h"

namespace uscal::ui {

class QtJobRunner : public JobRunner {
 public:
  QtJobRunner();
  // Waits for running work (components cancel their jobs before they go).
  ~QtJobRunner() override;

  void RunInBackground(std::function<void()> work) override;
  void PostToOwner(std::function<void()> task) override;

 private:
  QThreadPool pool_;
  // Queued calls are addressed to this object, which lives in the owner's thread; calls
  // still queued when it is destroyed are dropped by Qt.
  QObject receiver_;
};

}  // namespace uscal::ui
