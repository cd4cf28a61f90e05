#pragma once
// A JobRunner without Qt (the CLI, benches and tests): background work runs on a few worker
// threads of its own, and what is posted to the owner waits in a queue until the owner's
// thread calls RunPosted (its event loop). The GUI has ui/qt_job_runner.h instead.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/session/job_runner.h"

namespace uscal {

class ThreadJobRunner : public JobRunner {
 public:
  explicit ThreadJobRunner(int workers = 2);
  // Lets the work under way finish, drops work not yet started and tasks not yet run.
  ~ThreadJobRunner() override;
  ThreadJobRunner(const ThreadJobRunner&) = delete;
  ThreadJobRunner& operator=(const ThreadJobRunner&) = delete;

  void RunInBackground(std::function<void()> work) override;
  void PostToOwner(std::function<void()> task) override;  // any thread

  // On the owner's thread: runs the posted tasks, waiting up to `timeout_s` for the first.
  // Returns how many ran.
  int RunPosted(double timeout_s);
  // True while background work is queued or running.
  bool busy() const;

 private:
  void Work();

  mutable std::mutex mutex_;
  std::condition_variable work_changed_;
  std::condition_variable posted_changed_;
  std::deque<std::function<void()>> work_;
  std::deque<std::function<void()>> posted_;
  int running_ = 0;
  bool quitting_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace uscal
