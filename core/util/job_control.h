#pragma once
// Progress and cancellation for long jobs (architecture.md, "Long jobs"). A controller's
// Run(JobControl*) reports progress through it and checks cancelled() in its loops. The CLI
// passes a control that prints nothing (or a progress line); the GUI runs Run() on a worker
// thread and forwards progress to the GUI thread through queued signals.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace uscal {

struct JobProgress {
  std::string stage;   // "detecting lines", "refining", ...
  int64_t done = 0;
  int64_t total = 0;   // 0 when unknown
};

class JobControl {
 public:
  using ProgressCallback = std::function<void(const JobProgress&)>;

  JobControl() = default;
  explicit JobControl(ProgressCallback callback) : callback_(std::move(callback)) {}

  // Thread safe; may be called from any thread (the GUI's cancel button).
  void RequestCancel() { cancelled_.store(true); }
  bool cancelled() const { return cancelled_.load(); }

  // Thread safe; workers on several threads may report.
  void Report(const std::string& stage, int64_t done, int64_t total) const {
    if (!callback_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    callback_(JobProgress{stage, done, total});
  }

 private:
  ProgressCallback callback_;
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
};

// Null-safe helpers, so controllers accept a JobControl* that may be nullptr.
inline bool Cancelled(const JobControl* control) { return control != nullptr && control->cancelled(); }
inline void ReportProgress(const JobControl* control, const std::string& stage, int64_t done,
                           int64_t total) {
  if (control != nullptr) control->Report(stage, done, total);
}

}  // namespace uscal
