#include "devices/device_set.h"

#include <sstream>

#include "core/util/errors.h"
#include "devices/hid_foot_pedal.h"
#include "devices/opencv_frame_grabber.h"
#include "devices/sequence_playback.h"
#include "devices/simulated_ultrasound.h"

namespace uscal {
namespace {

std::vector<int> ParseCrop(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    try {
      values.push_back(std::stoi(item, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw InputError("--crop: '" + item + "' is not a whole number");
  }
  if (values.size() != 4) throw InputError("--crop: expected X,Y,W,H, got '" + text + "'");
  return values;
}

IgtlClientOptions IgtlOptions(const DeviceSetOptions& options, const std::string& address,
                              const std::string& flag) {
  IgtlClientOptions igtl = options.igtl_options;
  std::string why;
  if (!igtl.SetAddress(address, &why)) throw InputError(flag + ": " + why);
  if (!igtl.IsValid(&why)) throw InputError(flag + ": " + why);
  return igtl;
}

std::vector<std::shared_ptr<Device>> MakeFrameGrabberSet(const DeviceSetOptions& options) {
  FrameGrabberOptions grabber;
  grabber.source = options.video;
  if (!options.crop.empty()) {
    const std::vector<int> crop = ParseCrop(options.crop);
    grabber.crop_x = crop[0];
    grabber.crop_y = crop[1];
    grabber.crop_width = crop[2];
    grabber.crop_height = crop[3];
  }
  std::string why;
  if (!grabber.IsValid(&why)) throw InputError("--video: " + why);
  std::vector<std::shared_ptr<Device>> devices = {std::make_shared<OpenCvFrameGrabber>(grabber)};
  if (options.tracker.rfind("igtl:", 0) == 0) {
    IgtlClientOptions tracker = IgtlOptions(options, options.tracker.substr(5), "--tracker");
    tracker.use_arrival_time = true;  // the grabber stamps on this machine's clock
    devices.push_back(std::make_shared<IgtlClient>(tracker));
  } else if (options.tracker != "none") {
    throw InputError("--tracker: with --video give igtl:HOST:PORT (PLUS Server streaming the "
                     "tracker) or none, got '" + options.tracker + "'");
  }
  return devices;
}

std::shared_ptr<Device> MakeSimulatedPair(const DeviceSetOptions& options,
                                          const PlaybackOptions& playback) {
  const SimulationOptions simulation = SimulationFor(options);
  if (simulation.phantom != Phantom::kPivot) {
    return MakeSimulatedUltrasound(simulation, playback, options.simulated_operator);
  }
  // The stylus pivoting in its divot: a tracker without images.
  if (options.poses_only.empty()) {
    throw InputError(
        "--simulated pivot: the stylus alone, no images: record it with --poses-only StylusToTracker");
  }
  PlaybackOptions tracker = playback;
  tracker.deliver_images = false;
  return MakeSimulatedUltrasound(simulation, tracker);
}

}  // namespace

SimulationOptions SimulationFor(const DeviceSetOptions& options) {
  SimulationOptions simulation = options.simulation;
  const auto phantom = ParsePhantom(options.simulated);
  if (!phantom) throw InputError("--simulated: '" + options.simulated + "' is not one of " + AllPhantomNames());
  const auto protocol = ParseScanProtocol(options.protocol);
  if (!protocol) throw InputError("--protocol: '" + options.protocol + "' is not one of " + AllProtocolNames());
  simulation.phantom = *phantom;
  simulation.protocol = *protocol;
  std::string why;
  if (!simulation.IsValid(&why)) throw InputError("--simulated: " + why);
  return simulation;
}

namespace {

std::vector<std::shared_ptr<Device>> MakeSources(const DeviceSetOptions& options) {
  const int given = !options.igtl.empty() + !options.video.empty() + !options.simulated.empty() +
                    !options.playback.empty();
  if (given != 1) {
    throw InputError("uscal record: give one source: --igtl HOST:PORT, --video SOURCE --tracker ..., "
                     "--simulated PHANTOM or --playback FILE");
  }
  if (!options.igtl.empty()) return {std::make_shared<IgtlClient>(IgtlOptions(options, options.igtl, "--igtl"))};
  if (!options.video.empty()) return MakeFrameGrabberSet(options);
  PlaybackOptions playback;
  playback.speed = options.speed;
  std::string why;
  if (!playback.IsValid(&why)) throw InputError("--speed: " + why);
  if (!options.playback.empty()) return {std::make_shared<SequencePlayback>(options.playback, playback)};
  return {MakeSimulatedPair(options, playback)};
}

std::shared_ptr<Device> MakePedal(const DeviceSetOptions& options) {
  FootPedalOptions pedal;
  std::string why;
  if (!pedal.SetVidPid(options.pedal, &why)) throw InputError("--pedal: " + why);
  pedal.button = options.pedal_button;
  if (!options.pedal_layout.empty()) {
    pedal.layout = ParsePedalLayout(options.pedal_layout, &why);
    if (!pedal.layout) throw InputError("--pedal-layout: " + why);
  }
  if (!pedal.IsValid(&why)) throw InputError("--pedal: " + why);
  return std::make_shared<HidFootPedal>(pedal);
}

}  // namespace

std::vector<std::shared_ptr<Device>> MakeDeviceSet(const DeviceSetOptions& options) {
  std::vector<std::shared_ptr<Device>> devices = MakeSources(options);
  if (!options.pedal.empty()) devices.push_back(MakePedal(options));
  return devices;
}

AcquisitionOptions ForDeviceSet(const DeviceSetOptions& source, AcquisitionOptions acquisition) {
  const bool igtl_tracker = !source.igtl.empty() || source.tracker.rfind("igtl:", 0) == 0;
  if (igtl_tracker && source.poses_only.empty()) {
    // The probe keeps the sender's frame names: --probe-device ProbeToReference is the
    // tool every frame carries, recorded under that name.
    const std::string& probe = source.igtl_options.probe_device;
    acquisition.required_tools = {IgtlTransformName(probe, probe)};
  }
  if (source.poses_only.empty()) return acquisition;
  acquisition.poses_only_tool = source.poses_only;
  acquisition.required_tools = {source.poses_only};
  return acquisition;
}

}  // namespace uscal
