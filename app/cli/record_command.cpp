// uscal record: live acquisition to an .igs.mha (cli.md; devices/acquisition_component.h).
// One source: an OpenIGTLink server (PLUS Server, 3D Slicer), a frame grabber with a
// tracker, the simulated device pair, or a recording played back. The file is complete after
// every frame, so whatever stops the recording (the frame count, the duration, Ctrl-C, a
// dead server) leaves a readable sequence of every frame received.
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/util/errors.h"
#include "devices/acquisition_component.h"
#include "devices/hid_foot_pedal.h"
#include "devices/igtl_client.h"
#include "devices/manual_trigger.h"
#include "devices/opencv_frame_grabber.h"
#include "devices/sequence_playback.h"
#include "devices/simulated_ultrasound.h"

namespace uscal::cli {
namespace {

struct RecordArguments {
  // Sources (exactly one).
  std::string igtl;  // HOST:PORT
  std::string video;  // INDEX or FILE/URL, with --tracker
  std::string tracker;  // igtl:HOST:PORT or none
  std::string simulated;  // a phantom name
  std::string playback;  // an .igs.mha
  IgtlClientOptions igtl_options;
  std::string crop;  // X,Y,W,H
  SimulationOptions simulation;
  std::string protocol = "paper";
  double speed = 1;
  // What to record.
  int frames = 0;
  double duration = 0;
  std::string out;
  bool on_trigger = false;
  std::string pedal;  // VID:PID
  int pedal_button = 0;
  std::string pedal_layout;
  bool list_hid = false;
  AcquisitionOptions acquisition;
};

std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted.store(true); }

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

IgtlClientOptions IgtlOptions(const RecordArguments& args, const std::string& address,
                              const std::string& flag) {
  IgtlClientOptions options = args.igtl_options;
  std::string why;
  if (!options.SetAddress(address, &why)) throw InputError(flag + ": " + why);
  if (!options.IsValid(&why)) throw InputError(flag + ": " + why);
  return options;
}

std::vector<std::shared_ptr<Device>> MakeSources(const RecordArguments& args) {
  const int given = !args.igtl.empty() + !args.video.empty() + !args.simulated.empty() +
                    !args.playback.empty();
  if (given != 1) {
    throw InputError("uscal record: give one source: --igtl HOST:PORT, --video SOURCE --tracker ..., "
                     "--simulated PHANTOM or --playback FILE");
  }
  std::string why;
  if (!args.igtl.empty()) return {std::make_shared<IgtlClient>(IgtlOptions(args, args.igtl, "--igtl"))};
  if (!args.video.empty()) {
    FrameGrabberOptions grabber;
    grabber.source = args.video;
    if (!args.crop.empty()) {
      const std::vector<int> crop = ParseCrop(args.crop);
      grabber.crop_x = crop[0];
      grabber.crop_y = crop[1];
      grabber.crop_width = crop[2];
      grabber.crop_height = crop[3];
    }
    if (!grabber.IsValid(&why)) throw InputError("--video: " + why);
    std::vector<std::shared_ptr<Device>> devices = {std::make_shared<OpenCvFrameGrabber>(grabber)};
    if (args.tracker.rfind("igtl:", 0) == 0) {
      IgtlClientOptions tracker = IgtlOptions(args, args.tracker.substr(5), "--tracker");
      tracker.use_arrival_time = true;  // the grabber stamps on this machine's clock
      devices.push_back(std::make_shared<IgtlClient>(tracker));
    } else if (args.tracker != "none") {
      throw InputError("--tracker: with --video give igtl:HOST:PORT (PLUS Server streaming the "
                       "tracker) or none, got '" + args.tracker + "'");
    }
    return devices;
  }
  PlaybackOptions playback;
  playback.speed = args.speed;
  if (!playback.IsValid(&why)) throw InputError("--speed: " + why);
  if (!args.playback.empty()) return {std::make_shared<SequencePlayback>(args.playback, playback)};
  SimulationOptions simulation = args.simulation;
  const auto phantom = ParseSimulatedPhantom(args.simulated);
  if (!phantom) throw InputError("--simulated: '" + args.simulated + "' is not one of " + AllPhantomNames());
  const auto protocol = ParseScanProtocol(args.protocol);
  if (!protocol) throw InputError("--protocol: '" + args.protocol + "' is not one of " + AllProtocolNames());
  simulation.phantom = *phantom;
  simulation.protocol = *protocol;
  if (!simulation.IsValid(&why)) throw InputError("--simulated: " + why);
  if (simulation.phantom == SimulatedPhantom::kPivot) {
    throw InputError("--simulated pivot: tracker data only; uscal record needs images");
  }
  return {MakeSimulatedUltrasound(simulation, playback)};
}

// The Enter key as a capture trigger, read on its own thread without blocking shutdown.
class EnterKeyTrigger {
 public:
  explicit EnterKeyTrigger(std::shared_ptr<ManualTrigger> trigger)
      : trigger_(std::move(trigger)), thread_([this] { Run(); }) {}
  ~EnterKeyTrigger() {
    running_.store(false);
    thread_.join();
  }

 private:
  void Run() {
    std::string line;
    while (running_.load()) {
      pollfd p{STDIN_FILENO, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      if (!std::getline(std::cin, line)) return;  // stdin closed: no more presses
      trigger_->Fire();
    }
  }
  std::shared_ptr<ManualTrigger> trigger_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

// What the observer saw, for the main thread to wait on.
class RecordingWatch {
 public:
  AcquisitionObserver Observer() {
    AcquisitionObserver o;
    o.on_message = [](const std::string& line) { std::fprintf(stderr, "record: %s\n", line.c_str()); };
    o.on_transition = [this](AcquisitionState from, AcquisitionInput input, AcquisitionState to) {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool was_recording = from == AcquisitionState::kRecording ||
                                 from == AcquisitionState::kCapturing ||
                                 from == AcquisitionState::kStopping;
      if (to == AcquisitionState::kRecording || to == AcquisitionState::kCapturing) started_ = true;
      if (was_recording && (to == AcquisitionState::kConnected ||
                            to == AcquisitionState::kConnectionFailed)) {
        finished_ = true;
        failed_ = to == AcquisitionState::kConnectionFailed;
        recorder_failed_ = input == AcquisitionInput::kRecorderFailed;
        source_ended_ = source_ended_ || input == AcquisitionInput::kSourceEnded;
      }
      if (from == AcquisitionState::kRecording || from == AcquisitionState::kCapturing) {
        source_ended_ = source_ended_ || input == AcquisitionInput::kSourceEnded;
      }
      changed_.notify_all();
    };
    o.on_rejected = [this](AcquisitionState, AcquisitionInput input) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (input == AcquisitionInput::kRequestStartRecording ||
          input == AcquisitionInput::kRequestStartCapturing) {
        refused_ = true;
      }
      changed_.notify_all();
    };
    return o;
  }

  // Waits (in slices, so Ctrl-C is noticed) until `done`; calls `on_interrupt` once.
  void WaitUntil(const std::function<bool()>& done, const std::function<void()>& on_interrupt) {
    bool interrupt_sent = false;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done()) {
      changed_.wait_for(lock, std::chrono::milliseconds(100));
      if (g_interrupted.load() && !interrupt_sent) {
        interrupt_sent = true;
        lock.unlock();
        on_interrupt();
        lock.lock();
      }
    }
  }

  bool started_ = false, finished_ = false, failed_ = false, refused_ = false;
  bool recorder_failed_ = false, source_ended_ = false;

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
};

std::string FailureOf(const AcquisitionStats& stats) {
  return stats.failure.empty() ? "a device failed" : stats.failure;
}

int RunRecord(const RecordArguments& args) {
  if (args.list_hid) {
    std::string error;
    const std::vector<HidDeviceInfo> devices = ListHidDevices(&error);
    if (!error.empty()) throw InputError(error);
    std::fputs(HidDeviceListText(devices).c_str(), stdout);
    std::printf("known pedal layouts:\n");
    for (const PedalReportLayout& layout : KnownPedalLayouts()) {
      std::printf("  %04x:%04x  %s: %s\n", layout.vendor_id, layout.product_id, layout.name.c_str(),
                  layout.description.c_str());
    }
    return kExitOk;
  }
  RecordingOptions recording;
  recording.path = args.out;
  recording.max_frames = args.frames;
  recording.max_duration_s = args.duration;
  std::string why;
  if (args.out.empty()) throw InputError("--out: give the sequence to write (S.igs.mha)");
  if (!recording.IsValid(&why)) throw InputError("--out: " + why);
  if (!args.acquisition.IsValid(&why)) throw InputError("uscal record: " + why);
  if (!args.pedal.empty() && !args.on_trigger) {
    throw InputError("--pedal: the pedal captures single frames; add --on-trigger");
  }

  std::vector<std::shared_ptr<Device>> devices = MakeSources(args);
  std::shared_ptr<ManualTrigger> enter_key;
  if (args.on_trigger) {
    enter_key = std::make_shared<ManualTrigger>("Enter key");
    devices.push_back(enter_key);
  }
  if (!args.pedal.empty()) {
    FootPedalOptions pedal;
    if (!pedal.SetVidPid(args.pedal, &why)) throw InputError("--pedal: " + why);
    pedal.button = args.pedal_button;
    if (!args.pedal_layout.empty()) {
      pedal.layout = ParsePedalLayout(args.pedal_layout, &why);
      if (!pedal.layout) throw InputError("--pedal-layout: " + why);
    }
    if (!pedal.IsValid(&why)) throw InputError("--pedal: " + why);
    devices.push_back(std::make_shared<HidFootPedal>(pedal));
  }

  g_interrupted.store(false);
  const auto previous_handler = std::signal(SIGINT, OnInterrupt);
  RecordingWatch watch;
  AcquisitionComponent component(args.acquisition, devices, watch.Observer());
  component.RequestConnect();
  while (!component.WaitForState({AcquisitionState::kConnected, AcquisitionState::kConnectionFailed}, 0.1)) {
    if (g_interrupted.load()) {
      std::signal(SIGINT, previous_handler);
      throw InputError("uscal record: interrupted while connecting; nothing recorded");
    }
  }
  if (component.state() == AcquisitionState::kConnectionFailed) {
    std::signal(SIGINT, previous_handler);
    throw InputError(FailureOf(component.stats()));
  }
  std::unique_ptr<EnterKeyTrigger> keyboard;
  if (args.on_trigger) {
    std::fprintf(stderr, "record: press Enter%s to capture a frame, Ctrl-C to stop\n",
                 args.pedal.empty() ? "" : " or the pedal");
    keyboard = std::make_unique<EnterKeyTrigger>(enter_key);
    component.RequestStartCapturing(recording);
  } else {
    component.RequestStartRecording(recording);
  }
  watch.WaitUntil([&] { return watch.finished_ || watch.refused_; }, [&] { component.RequestStop(); });
  keyboard.reset();
  std::signal(SIGINT, previous_handler);

  const AcquisitionStats stats = component.stats();
  const long long recorded = stats.frames_recorded;
  const std::string holds = args.out + " holds " + std::to_string(recorded) + " frame" +
                            (recorded == 1 ? "" : "s") +
                            (args.frames > 0 ? " (" + std::to_string(args.frames) + " requested)" : "");
  if (watch.refused_) throw InputError("uscal record: the recording could not start");
  if (watch.failed_) throw InputError(FailureOf(stats) + "; " + holds);
  if (watch.recorder_failed_) throw InputError("uscal record: writing failed; " + holds);
  if (recorded == 0) throw InputError("uscal record: no frame arrived; nothing recorded");
  std::printf("recorded %lld frames to %s\n", recorded, args.out.c_str());
  std::printf("%s\n", stats.BriefReport().c_str());
  if (args.frames > 0 && recorded < args.frames && watch.source_ended_) {
    std::printf("note: the source ended after %lld of the %d frames requested\n", recorded, args.frames);
  }
  return kExitOk;
}

}  // namespace

void AddRecordCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RecordArguments>();
  CLI::App* cmd = app.add_subcommand(
      "record", "record tracked ultrasound live to an .igs.mha (OpenIGTLink, frame grabber, simulated)");
  IgtlClientOptions& igtl = args->igtl_options;
  cmd->add_option("--igtl", args->igtl, "OpenIGTLink server HOST:PORT (PLUS Server, 3D Slicer)");
  cmd->add_option("--image-device", igtl.image_device, "IMAGE device name to record (default: any)");
  cmd->add_option("--probe-device", igtl.probe_device, "TRANSFORM device of the probe")
      ->capture_default_str();
  cmd->add_option("--connect-timeout", igtl.connect_timeout_s, "seconds to reach the server")
      ->capture_default_str();
  cmd->add_option("--reconnect-timeout", igtl.reconnect_timeout_s,
                  "seconds to get a dropped connection back before giving up")
      ->capture_default_str();
  cmd->add_option("--video", args->video, "frame grabber: capture device INDEX, or a video FILE/URL");
  cmd->add_option("--tracker", args->tracker, "with --video: igtl:HOST:PORT or none");
  cmd->add_option("--crop", args->crop, "with --video: the ultrasound image X,Y,W,H in the frame");
  cmd->add_option("--simulated", args->simulated, "the simulated device pair: " + AllPhantomNames());
  SimulationOptions& sim = args->simulation;
  cmd->add_option("--protocol", args->protocol, "simulated scan protocol")->capture_default_str();
  cmd->add_option("--seed", sim.seed, "simulated scan seed")->capture_default_str();
  cmd->add_option("--sim-frames", sim.frames, "frames the simulated scan lasts (default: the protocol's)");
  cmd->add_option("--frame-rate", sim.frame_rate_hz, "simulated frames per second")->capture_default_str();
  cmd->add_option("--latency", sim.latency_s, "simulated video-tracker latency, s")->capture_default_str();
  cmd->add_option("--noise-pos", sim.noise_position_mm, "simulated tracker noise, mm RMS")
      ->capture_default_str();
  cmd->add_option("--noise-rot", sim.noise_rotation_deg, "simulated tracker noise, degrees RMS")
      ->capture_default_str();
  cmd->add_option("--width", sim.width, "simulated image width")->capture_default_str();
  cmd->add_option("--height", sim.height, "simulated image height")->capture_default_str();
  cmd->add_option("--playback", args->playback, "replay a recorded .igs.mha at its timing");
  cmd->add_option("--speed", args->speed, "simulated/playback speed (1: real time)")->capture_default_str();
  cmd->add_option("--frames", args->frames, "stop after N frames");
  cmd->add_option("--duration", args->duration, "stop after S seconds of frames");
  cmd->add_option("--out", args->out, "the sequence to write, S.igs.mha");
  cmd->add_flag("--on-trigger", args->on_trigger,
                "record one frame per trigger (Enter key, --pedal) instead of continuously");
  cmd->add_option("--pedal", args->pedal, "USB foot pedal VID:PID (hex) as the trigger");
  cmd->add_option("--pedal-button", args->pedal_button, "pedal button that captures (0: any)")
      ->capture_default_str();
  cmd->add_option("--pedal-layout", args->pedal_layout,
                  "report layout bits:BYTE:MASK,... or keys:BYTE:CODE,... (default: the known one)");
  cmd->add_flag("--list-hid", args->list_hid, "list HID devices and known pedal layouts, then exit");
  AcquisitionOptions& acq = args->acquisition;
  cmd->add_option("--video-offset", acq.video_time_offset_s,
                  "seconds added to video timestamps before pairing (uscal temporal-calibrate)")
      ->capture_default_str();
  cmd->add_option("--max-pose-gap", acq.max_pose_gap_s,
                  "a pose farther than this in time from the image is INVALID, s")
      ->capture_default_str();
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunRecord(*args); });
  });
}

}  // namespace uscal::cli
