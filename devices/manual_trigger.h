#pragma once
// A trigger fired by software: the GUI's space bar and capture button, a script. Fire() may
// be called from any thread; presses before Start() or after Stop() go nowhere.
#include <mutex>
#include <string>

#include "devices/device.h"

namespace uscal {

class ManualTrigger : public Trigger {
 public:
  explicit ManualTrigger(std::string name = "space bar") : name_(std::move(name)) {}

  std::string name() const override { return name_; }
  void Start(DeviceSink* sink) override;
  void Stop() override;
  // True when the press was delivered (the trigger is started).
  bool Fire();

 private:
  std::string name_;
  std::mutex mutex_;
  DeviceSink* sink_ = nullptr;
};

}  // namespace uscal
