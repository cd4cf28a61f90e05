#pragma once
// The thread a device delivers from, with a stop request that also interrupts sleeps, so a
// device pacing frames at a recorded timing stops at once. Declare it as the LAST member of
// a device: members are destroyed in reverse order, so the thread is joined before anything
// its loop uses goes away.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace uscal {

class DeviceThread {
 public:
  using Loop = std::function<void(const DeviceThread& thread)>;

  DeviceThread() = default;
  ~DeviceThread() { Stop(); }
  DeviceThread(const DeviceThread&) = delete;
  DeviceThread& operator=(const DeviceThread&) = delete;

  // Runs `loop` on a new thread (stopping a previous one first). The loop returns when
  // stop_requested() turns true, or when it has nothing more to deliver.
  void Start(Loop loop);
  // Requests the stop, wakes any sleep and joins. Safe to call twice.
  void Stop();

  bool stop_requested() const { return stop_.load(); }
  // Sleeps until `deadline` or a stop request; false when stopped.
  bool SleepUntil(std::chrono::steady_clock::time_point deadline) const;
  bool SleepFor(double seconds) const;

 private:
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  mutable std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace uscal
