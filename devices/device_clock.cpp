#include "devices/device_clock.h"

#include <chrono>

namespace uscal {

double DeviceClockSeconds() {
  using Clock = std::chrono::steady_clock;
  static const Clock::time_point epoch = Clock::now();
  return std::chrono::duration<double>(Clock::now() - epoch).count();
}

}  // namespace uscal
