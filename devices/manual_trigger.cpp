#include "devices/manual_trigger.h"

namespace uscal {

void ManualTrigger::Start(DeviceSink* sink) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sink_ = sink;
  }
  sink->OnDeviceStatus({name_, DeviceStatus::kConnected, ""});
}

void ManualTrigger::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  sink_ = nullptr;
}

bool ManualTrigger::Fire() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sink_ == nullptr) return false;
  sink_->OnTrigger({name_});
  return true;
}

}  // namespace uscal
