#pragma once
// A USB HID foot pedal through hidapi's hidraw backend (libhidapi-hidraw): list the HID
// devices, open one by VID:PID, and turn a press of the chosen button into a "capture frame"
// trigger. Linux gives /dev/hidraw* to root only unless a udev rule grants access
// (docs/devices.md has the rule); opening then fails with a message that says so. A pedal
// unplugged while in use reports kConnectionLost and is reopened when it comes back.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "devices/device.h"
#include "devices/device_thread.h"
#include "devices/pedal_report.h"

namespace uscal {

struct HidDeviceInfo {
  std::string path;  // /dev/hidrawN
  uint16_t vendor_id = 0, product_id = 0;
  std::string manufacturer, product, serial;
  int interface_number = -1;
  bool accessible = false;  // this user may open it (read and write permission)
};

// Every HID device hidapi sees (empty when there are none or the backend cannot start;
// `error` says which when non-null).
std::vector<HidDeviceInfo> ListHidDevices(std::string* error = nullptr);
// "05f3:00ff  VEC USB Footpedal  /dev/hidraw3  known layout vec-infinity", one line each.
std::string HidDeviceListText(const std::vector<HidDeviceInfo>& devices);

struct FootPedalOptions {
  uint16_t vendor_id = 0, product_id = 0;
  // The button that captures a frame, 1-based; 0: any button.
  int button = 0;
  // Report layout; default: the known layout of the device (devices/pedal_report.h).
  std::optional<PedalReportLayout> layout;
  double reopen_interval_s = 1.0;  // after an unplug, how often to look for the pedal again

  // "05f3:00ff" (hex) -> vendor and product id.
  bool SetVidPid(const std::string& text, std::string* why);
  // Valid when the ids are set and a layout is given or known for them.
  bool IsValid(std::string* why) const;
  const PedalReportLayout& EffectiveLayout() const;  // only when IsValid()
};

class HidFootPedal : public Trigger {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit HidFootPedal(FootPedalOptions options);
  ~HidFootPedal() override;

  std::string name() const override;
  void Start(DeviceSink* sink) override;
  void Stop() override;

  // Why the pedal cannot be opened now, in words ("no HID device 05f3:00ff is connected",
  // "permission denied on /dev/hidraw3: ..."); nullopt when it can.
  static std::optional<std::string> ProblemOpening(uint16_t vendor_id, uint16_t product_id,
                                                   std::string* path);

 private:
  void Run(DeviceSink* sink, const DeviceThread& thread);

  FootPedalOptions options_;
  DeviceThread thread_;  // last member: joined first
};

}  // namespace uscal
