#include "devices/hid_foot_pedal.h"

#include <hidapi/hidapi.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace uscal {

namespace {

constexpr int kReadSliceMs = 100;  // how often a waiting read checks for a stop request
constexpr size_t kMaxReport = 64;  // full-speed HID reports are at most 64 bytes

std::string Narrow(const wchar_t* text) {
  std::string out;
  for (; text != nullptr && *text != 0; ++text) out += *text < 128 ? static_cast<char>(*text) : '?';
  return out;
}

std::string VidPid(uint16_t vendor_id, uint16_t product_id) {
  char text[16];
  std::snprintf(text, sizeof(text), "%04x:%04x", vendor_id, product_id);
  return text;
}

// hid_init is not thread safe and must run once.
bool InitHidApi(std::string* error) {
  static std::once_flag once;
  static int result = -1;
  std::call_once(once, [] { result = hid_init(); });
  if (result != 0 && error != nullptr) *error = "hidapi could not start: " + Narrow(hid_error(nullptr));
  return result == 0;
}

}  // namespace

std::vector<HidDeviceInfo> ListHidDevices(std::string* error) {
  std::vector<HidDeviceInfo> devices;
  if (!InitHidApi(error)) return devices;
  hid_device_info* list = hid_enumerate(0, 0);
  for (const hid_device_info* d = list; d != nullptr; d = d->next) {
    HidDeviceInfo info;
    info.path = d->path != nullptr ? d->path : "";
    info.vendor_id = d->vendor_id;
    info.product_id = d->product_id;
    info.manufacturer = Narrow(d->manufacturer_string);
    info.product = Narrow(d->product_string);
    info.serial = Narrow(d->serial_number);
    info.interface_number = d->interface_number;
    info.accessible = !info.path.empty() && ::access(info.path.c_str(), R_OK | W_OK) == 0;
    devices.push_back(info);
  }
  hid_free_enumeration(list);
  return devices;
}

std::string HidDeviceListText(const std::vector<HidDeviceInfo>& devices) {
  if (devices.empty()) return "no HID devices found\n";
  std::string text;
  for (const HidDeviceInfo& d : devices) {
    const PedalReportLayout* layout = FindPedalLayout(d.vendor_id, d.product_id);
    text += VidPid(d.vendor_id, d.product_id) + "  " +
            (d.manufacturer.empty() ? "" : d.manufacturer + " ") + d.product + "  " + d.path +
            (d.accessible ? "" : "  (no permission: see docs/devices.md, udev rule)") +
            (layout != nullptr ? "  known layout " + layout->name : "") + "\n";
  }
  return text;
}

bool FootPedalOptions::SetVidPid(const std::string& text, std::string* why) {
  unsigned vendor = 0, product = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%4x:%4x%c", &vendor, &product, &rest) != 2) {
    if (why != nullptr) *why = "'" + text + "' is not VID:PID in hex (e.g. 05f3:00ff)";
    return false;
  }
  vendor_id = static_cast<uint16_t>(vendor);
  product_id = static_cast<uint16_t>(product);
  return true;
}

bool FootPedalOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (vendor_id == 0 && product_id == 0) return fail("the pedal's VID:PID is not set");
  if (!layout && FindPedalLayout(vendor_id, product_id) == nullptr) {
    return fail("no known report layout for " + VidPid(vendor_id, product_id) +
                ": give one (bits:BYTE:MASKS or keys:BYTE:CODES, docs/devices.md)");
  }
  if (button < 0 || button > static_cast<int>(EffectiveLayout().codes.size())) {
    return fail("the pedal has buttons 1 to " + std::to_string(EffectiveLayout().codes.size()) +
                " (0: any)");
  }
  if (!(reopen_interval_s > 0)) return fail("reopen_interval_s must be > 0");
  return true;
}

const PedalReportLayout& FootPedalOptions::EffectiveLayout() const {
  return layout ? *layout : *FindPedalLayout(vendor_id, product_id);
}

HidFootPedal::HidFootPedal(FootPedalOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("foot pedal: " + why);
}

HidFootPedal::~HidFootPedal() { Stop(); }

std::string HidFootPedal::name() const {
  return "foot pedal " + VidPid(options_.vendor_id, options_.product_id);
}

void HidFootPedal::Start(DeviceSink* sink) {
  thread_.Start([this, sink](const DeviceThread& thread) { Run(sink, thread); });
}

void HidFootPedal::Stop() { thread_.Stop(); }

std::optional<std::string> HidFootPedal::ProblemOpening(uint16_t vendor_id, uint16_t product_id,
                                                        std::string* path) {
  std::string error;
  const std::vector<HidDeviceInfo> devices = ListHidDevices(&error);
  if (!error.empty()) return error;
  for (const HidDeviceInfo& d : devices) {
    if (d.vendor_id != vendor_id || d.product_id != product_id) continue;
    *path = d.path;
    if (!d.accessible) {
      return "permission denied on " + d.path +
             ": install the udev rule of docs/devices.md, then unplug and replug the pedal";
    }
    return std::nullopt;
  }
  return "no HID device " + VidPid(vendor_id, product_id) + " is connected (" +
         std::to_string(devices.size()) + " HID devices present; `uscal record --list-hid` lists them)";
}

void HidFootPedal::Run(DeviceSink* sink, const DeviceThread& thread) {
  const PedalReportLayout& layout = options_.EffectiveLayout();
  bool connected_once = false;
  while (!thread.stop_requested()) {
    std::string path;
    const std::optional<std::string> problem =
        ProblemOpening(options_.vendor_id, options_.product_id, &path);
    hid_device* device = problem ? nullptr : hid_open_path(path.c_str());
    if (device == nullptr) {
      if (!connected_once) {
        sink->OnDeviceStatus({name(), DeviceStatus::kFailed,
                              problem ? *problem : "cannot open " + path + ": " + Narrow(hid_error(nullptr))});
        return;
      }
      if (!thread.SleepFor(options_.reopen_interval_s)) return;
      continue;
    }
    sink->OnDeviceStatus({name(), connected_once ? DeviceStatus::kReconnected : DeviceStatus::kConnected,
                          "capture on " + (options_.button == 0 ? std::string("any button")
                                                               : "button " + std::to_string(options_.button)) +
                              " (" + layout.name + ")"});
    connected_once = true;
    PedalPressDetector presses;
    unsigned char report[kMaxReport];
    while (!thread.stop_requested()) {
      const int n = hid_read_timeout(device, report, sizeof(report), kReadSliceMs);
      if (n < 0) {
        sink->OnDeviceStatus({name(), DeviceStatus::kConnectionLost,
                              "the pedal stopped answering (unplugged?); waiting for it"});
        break;
      }
      if (n == 0) continue;
      for (int button : presses.Feed(HeldButtons(layout, report, static_cast<size_t>(n)))) {
        if (options_.button == 0 || button == options_.button) sink->OnTrigger({name()});
      }
    }
    hid_close(device);
  }
}

}  // namespace uscal
