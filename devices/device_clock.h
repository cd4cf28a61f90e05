#pragma once
// The time base of live local devices (frame grabber, pedal, OpenIGTLink arrival times):
// seconds on the monotonic clock since the first call in this process. Monotonic, so a
// wall-clock adjustment during a recording cannot reorder frames and poses.
namespace uscal {

double DeviceClockSeconds();

}  // namespace uscal
