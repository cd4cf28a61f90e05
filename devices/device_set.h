#pragma once
// Builds the devices of one acquisition from a description of the source: the part of
// `uscal record`'s flags that says where images and poses come from, which the live view of
// uscal-studio fills from its source chooser too, so both make the same devices the same way.
// Messages name the `uscal record` flag that holds the value (the GUI labels its fields so).
#include <memory>
#include <string>
#include <vector>

#include "core/simulation/simulation_options.h"
#include "devices/acquisition_options.h"
#include "devices/device.h"
#include "devices/igtl_client.h"

namespace uscal {

class SimulatedOperatorLink;

struct DeviceSetOptions {
  // Sources: exactly one of these is set.
  std::string igtl;       // HOST:PORT of an OpenIGTLink server (PLUS Server, 3D Slicer)
  std::string video;      // frame grabber: capture device INDEX, or a video FILE/URL
  std::string simulated;  // the simulated device pair: a phantom name (AllPhantomNames())
  std::string playback;   // a recorded .igs.mha/.igs.mhd replayed at its timing
  // With `video`: "igtl:HOST:PORT" (a PLUS Server streaming the tracker) or "none".
  std::string tracker;
  std::string crop;  // with `video`: X,Y,W,H of the ultrasound image in the frame; "": all
  IgtlClientOptions igtl_options;  // the address is set from `igtl` / `tracker`
  SimulationOptions simulation;    // the phantom and protocol are set from the names
  std::string protocol = "paper";  // simulated scan protocol (AllProtocolNames())
  // With a protocol whose operator follows advice: how the live calibration's advice
  // reaches it (devices/simulated_ultrasound.h); none: the operator hears nothing.
  std::shared_ptr<SimulatedOperatorLink> simulated_operator;
  double speed = 1;                // simulated/playback speed; 1: real time
  // Optional USB HID foot pedal as a trigger: VID:PID (hex), button (0: any), layout.
  std::string pedal;
  int pedal_button = 0;
  std::string pedal_layout;  // bits:BYTE:MASK,... or keys:BYTE:CODE,...; "": the known one
  // A tool's name: record a frame for every sample of that tool, without images (`uscal
  // record --poses-only TOOL`); "": a frame for every image.
  std::string poses_only;
};

// The source's devices, then the pedal when one is given. Throws InputError (one line naming
// the flag) when the description is incomplete or a value is malformed; a playback file with
// a bad header is an InputError too.
std::vector<std::shared_ptr<Device>> MakeDeviceSet(const DeviceSetOptions& options);

// The simulated scan of `--simulated PHANTOM --protocol NAME` (its phantom and protocol set
// from the names). Throws InputError naming the flag for an unknown name or invalid options.
SimulationOptions SimulationFor(const DeviceSetOptions& options);

// The acquisition settings that go with the source: with `poses_only`, a frame for every
// sample of that tool, which is then the one tool every frame must carry; with an
// OpenIGTLink tracker, the probe's transform under the sender's name.
AcquisitionOptions ForDeviceSet(const DeviceSetOptions& source, AcquisitionOptions acquisition);

}  // namespace uscal
