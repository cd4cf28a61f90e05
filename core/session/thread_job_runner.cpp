#include "core/session/thread_job_runner.h"

#include <chrono>

namespace uscal {

ThreadJobRunner::ThreadJobRunner(int workers) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { Work(); });
}

ThreadJobRunner::~ThreadJobRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quitting_ = true;
    work_.clear();
  }
  work_changed_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void ThreadJobRunner::RunInBackground(std::function<void()> work) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    work_.push_back(std::move(work));
  }
  work_changed_.notify_one();
}

void ThreadJobRunner::PostToOwner(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    posted_.push_back(std::move(task));
  }
  posted_changed_.notify_all();
}

int ThreadJobRunner::RunPosted(double timeout_s) {
  std::deque<std::function<void()>> tasks;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    posted_changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                             [this] { return !posted_.empty(); });
    tasks.swap(posted_);
  }
  for (auto& task : tasks) task();
  return static_cast<int>(tasks.size());
}

bool ThreadJobRunner::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_ > 0 || !work_.empty();
}

void ThreadJobRunner::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_changed_.wait(lock, [this] { return quitting_ || !work_.empty(); });
    if (quitting_) return;
    std::function<void()> work = std::move(work_.front());
    work_.pop_front();
    ++running_;
    lock.unlock();
    work();
    lock.lock();
    --running_;
  }
}

}  // namespace uscal
