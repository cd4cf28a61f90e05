#pragma once
// A DeviceSink for device tests: keeps everything a device delivers, thread safe, with
// bounded waits for what a test expects to arrive. Declare it before the device it listens
// to: the device's thread may call it until the device is destroyed.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "devices/device.h"

namespace uscal::testing {

class CollectingSink : public DeviceSink {
 public:
  void OnVideoFrame(VideoFrame frame) override { Add([&] { frames.push_back(std::move(frame)); }); }
  void OnToolPose(ToolPose pose) override { Add([&] { poses.push_back(std::move(pose)); }); }
  void OnTrigger(TriggerEvent event) override { Add([&] { triggers.push_back(std::move(event)); }); }
  void OnDeviceStatus(DeviceStatusEvent event) override {
    Add([&] { statuses.push_back(std::move(event)); });
  }
  void OnMessageSkipped(SkippedMessage skipped) override {
    Add([&] { skips.push_back(std::move(skipped)); });
  }

  // Waits up to timeout_s for `done` (called under the lock) to be true.
  bool WaitFor(const std::function<bool()>& done, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::duration<double>(timeout_s), done);
  }
  bool WaitForStatus(DeviceStatus status, double timeout_s) {
    return WaitFor([&] { return HasStatus(status); }, timeout_s);
  }
  bool HasStatus(DeviceStatus status) const {
    for (const DeviceStatusEvent& e : statuses) {
      if (e.status == status) return true;
    }
    return false;
  }
  // The message of the first event with `status` ("" if none); later events (a reconnect
  // attempt) may follow it.
  std::string MessageOf(DeviceStatus status) const {
    for (const DeviceStatusEvent& e : statuses) {
      if (e.status == status) return e.message;
    }
    return "";
  }

  std::mutex mutex;  // guards the vectors below for readers too
  std::vector<VideoFrame> frames;
  std::vector<ToolPose> poses;
  std::vector<TriggerEvent> triggers;
  std::vector<DeviceStatusEvent> statuses;
  std::vector<SkippedMessage> skips;

 private:
  void Add(const std::function<void()>& add) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      add();
    }
    changed.notify_all();
  }
  std::condition_variable changed;
};

}  // namespace uscal::testing
