#include "devices/device.h"

namespace uscal {

const char* DeviceStatusName(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::kConnected: return "connected";
    case DeviceStatus::kConnectionLost: return "connection lost";
    case DeviceStatus::kReconnected: return "reconnected";
    case DeviceStatus::kFailed: return "failed";
    case DeviceStatus::kEnded: return "ended";
  }
  return "?";
}

}  // namespace uscal
