#include "devices/device_thread.h"

namespace uscal {

void DeviceThread::Start(Loop loop) {
  Stop();
  stop_.store(false);
  thread_ = std::thread([this, loop = std::move(loop)] { loop(*this); });
}

void DeviceThread::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool DeviceThread::SleepUntil(std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_until(lock, deadline, [this] { return stop_.load(); });
  return !stop_.load();
}

bool DeviceThread::SleepFor(double seconds) const {
  const auto duration = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(seconds));
  return SleepUntil(std::chrono::steady_clock::now() + duration);
}

}  // namespace uscal
