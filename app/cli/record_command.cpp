// uscal record: live acquisition to an .igs.mha (cli.md; devices/acquisition_component.h).
// One source: an OpenIGTLink server (PLUS Server, 3D Slicer), a frame grabber with a
// tracker, the simulated device pair, or a recording played back. The file is complete after
// every frame, so whatever stops the recording (the frame count, the duration, Ctrl-C, a
// dead server) leaves a readable sequence of every frame received.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/confirm_keys.h"
#include "app/cli/exit_codes.h"
#include "app/cli/progress_line.h"
#include "app/cli/record_live.h"
#include "app/cli/standard_output.h"
#include "core/util/errors.h"
#include "devices/acquisition_component.h"
#include "devices/device_set.h"
#include "devices/hid_foot_pedal.h"
#include "devices/manual_trigger.h"

namespace uscal::cli {
namespace {

struct RecordArguments {
  DeviceSetOptions devices;  // the source and the pedal (devices/device_set.h)
  // What to record.
  int frames = 0;
  double duration = 0;
  std::string out;
  bool on_trigger = false;
  bool list_hid = false;
  AcquisitionOptions acquisition;
  LiveRecordArguments live;  // --live-calibrate
};

std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted.store(true); }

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
    o.on_message = [](const std::string& line) { PrintLineAboveProgress("record: " + line); };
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

  // Waits (in slices, so Ctrl-C is noticed) until `done`, calling `each_slice` after every
  // slice without the lock held; calls `on_interrupt` once.
  void WaitUntil(const std::function<bool()>& done, const std::function<void()>& on_interrupt,
                 const std::function<void()>& each_slice) {
    bool interrupt_sent = false;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done()) {
      changed_.wait_for(lock, std::chrono::milliseconds(100));
      lock.unlock();
      each_slice();
      lock.lock();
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
  // The duration bounds the run in wall-clock time too, whatever the source does (a peer
  // that stalls sends no frame to measure it by); a replay slower than real time needs
  // proportionally longer, and a second more lets the last frames through.
  if (args.duration > 0 && args.devices.speed > 0) {
    recording.max_wall_s = args.duration / std::min(1.0, args.devices.speed) + 1;
  }
  std::string why;
  if (args.out.empty()) throw InputError("--out: give the sequence to write (S.igs.mha)");
  RefuseStandardOutput("--out", args.out, "a sequence (binary pixels, written as it arrives)");
  if (!recording.IsValid(&why)) throw InputError("--out: " + why);
  const AcquisitionOptions acquisition = ForDeviceSet(args.devices, args.acquisition);
  if (!acquisition.IsValid(&why)) throw InputError("uscal record: " + why);
  const bool confirms = args.live.phantom == PhantomName(Phantom::kCrossWire);
  if (!args.devices.pedal.empty() && !args.on_trigger && !confirms) {
    throw InputError(
        "--pedal: the pedal captures single frames (add --on-trigger) or confirms the live "
        "cross-wire's suggestions (--live-calibrate cross-wire)");
  }
  DeviceSetOptions source = args.devices;
  UseLiveDefinitionInSimulation(args.live, &source);

  const std::optional<ScanProtocol> protocol = ParseScanProtocol(source.protocol);
  if (!source.simulated.empty() && protocol && FollowsAdvice(*protocol)) {
    if (args.live.phantom.empty()) {
      throw InputError("--protocol " + source.protocol +
                       ": the operator follows the live calibration's advice; add "
                       "--live-calibrate PHANTOM");
    }
    source.simulated_operator = std::make_shared<SimulatedOperatorLink>();
  }
  std::vector<std::shared_ptr<Device>> devices = MakeDeviceSet(source);
  std::shared_ptr<ManualTrigger> enter_key;
  if (args.on_trigger) {
    enter_key = std::make_shared<ManualTrigger>("Enter key");
    devices.push_back(enter_key);
  }

  if (!args.live.phantom.empty() && args.on_trigger) {
    throw InputError("--live-calibrate calibrates a continuous recording: drop --on-trigger");
  }
  AcquisitionComponent* acquiring = nullptr;
  std::unique_ptr<LiveRecording> live;
  if (!args.live.phantom.empty()) {
    live = std::make_unique<LiveRecording>(args.live, args.out, source,
                                           [&acquiring] { acquiring->RequestStop(); },
                                           source.simulated_operator);
  }

  g_interrupted.store(false);
  const auto previous_handler = std::signal(SIGINT, OnInterrupt);
  RecordingWatch watch;
  AcquisitionObserver observer = watch.Observer();
  if (live) live->Attach(&observer);
  AcquisitionComponent component(acquisition, devices, observer);
  acquiring = &component;
  component.RequestConnect();
  while (!component.WaitForState({AcquisitionState::kConnected, AcquisitionState::kConnectionFailed,
                                  AcquisitionState::kSourceEnded},
                                 0.1)) {
    if (g_interrupted.load()) {
      std::signal(SIGINT, previous_handler);
      throw InputError("uscal record: interrupted while connecting; nothing recorded");
    }
  }
  if (component.state() == AcquisitionState::kConnectionFailed) {
    std::signal(SIGINT, previous_handler);
    throw InputError(FailureOf(component.stats()));
  }
  if (component.state() == AcquisitionState::kSourceEnded) {
    std::signal(SIGINT, previous_handler);
    throw InputError("uscal record: the source ended while connecting; nothing recorded");
  }
  std::unique_ptr<EnterKeyTrigger> keyboard;
  std::unique_ptr<ConfirmKeys> confirm_keys;
  if (live && live->WantsConfirmations()) {
    std::fprintf(stderr, "record: press space or Enter%s to confirm the suggested cross, Ctrl-C "
                 "to stop\n", args.devices.pedal.empty() ? "" : " or the pedal");
    confirm_keys = std::make_unique<ConfirmKeys>([&live] { live->Confirm(); });
  }
  if (args.on_trigger) {
    std::fprintf(stderr, "record: press Enter%s to capture a frame, Ctrl-C to stop\n",
                 args.devices.pedal.empty() ? "" : " or the pedal");
    keyboard = std::make_unique<EnterKeyTrigger>(enter_key);
    component.RequestStartCapturing(recording);
  } else {
    component.RequestStartRecording(recording);
  }
  ProgressLine progress("frames");
  watch.WaitUntil(
      [&] { return watch.finished_ || watch.refused_; }, [&] { component.RequestStop(); },
      [&] {
        if (live) live->Pump();
        progress.Show({"recording", component.stats().frames_recorded, args.frames});
      });
  progress.Finish();
  keyboard.reset();
  confirm_keys.reset();
  std::signal(SIGINT, previous_handler);

  const AcquisitionStats stats = component.stats();
  const long long recorded = stats.frames_recorded;
  const std::string requested =
      args.frames > 0 ? " (" + std::to_string(args.frames) + " requested)" : "";
  const std::string holds = recorded == 0
                                ? "no frame recorded, " + args.out + " not written" + requested
                                : args.out + " holds " + std::to_string(recorded) + " frame" +
                                      (recorded == 1 ? "" : "s") + requested;
  if (watch.refused_) throw InputError("uscal record: the recording could not start");
  // What came and what was kept (received, recorded, skipped with reasons), also when the
  // recording failed: then on stderr, before the one line saying why.
  if (watch.failed_ || watch.recorder_failed_ || recorded == 0) {
    std::fprintf(stderr, "record: %s\n", stats.BriefReport().c_str());
  }
  if (watch.failed_) throw InputError(FailureOf(stats) + "; " + holds);
  if (watch.recorder_failed_) throw InputError("uscal record: writing failed; " + holds);
  if (recorded == 0) throw InputError("uscal record: no frame arrived; nothing recorded");
  std::printf("recorded %lld frames to %s\n", recorded, args.out.c_str());
  std::printf("%s\n", stats.BriefReport().c_str());
  if (args.frames > 0 && recorded < args.frames && watch.source_ended_) {
    std::printf("note: the source ended after %lld of the %d frames requested\n", recorded, args.frames);
  }
  if (live) return live->Finish(source);
  return kExitOk;
}

}  // namespace

void AddRecordCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RecordArguments>();
  CLI::App* cmd = app.add_subcommand(
      "record", "record tracked ultrasound live to an .igs.mha (OpenIGTLink, frame grabber, simulated)");
  DeviceSetOptions& source = args->devices;
  IgtlClientOptions& igtl = source.igtl_options;
  cmd->add_option("--igtl", source.igtl, "OpenIGTLink server HOST:PORT (PLUS Server, 3D Slicer)");
  cmd->add_option("--image-device", igtl.image_device, "IMAGE device name to record (default: any)");
  cmd->add_option("--probe-device", igtl.probe_device, "TRANSFORM device of the probe")
      ->capture_default_str();
  cmd->add_option("--connect-timeout", igtl.connect_timeout_s, "seconds to reach the server")
      ->capture_default_str();
  cmd->add_option("--reconnect-timeout", igtl.reconnect_timeout_s,
                  "seconds to get a dropped connection back before giving up")
      ->capture_default_str();
  cmd->add_option(
         "--read-timeout", igtl.read_timeout_s,
         "seconds without a message before the server is taken for stalled and reconnected")
      ->capture_default_str();
  cmd->add_option("--video", source.video, "frame grabber: capture device INDEX, or a video FILE/URL");
  cmd->add_option("--tracker", source.tracker, "with --video: igtl:HOST:PORT or none");
  cmd->add_option("--crop", source.crop, "with --video: the ultrasound image X,Y,W,H in the frame");
  cmd->add_option("--simulated", source.simulated, "the simulated device pair: " + AllPhantomNames());
  SimulationOptions& sim = source.simulation;
  cmd->add_option("--protocol", source.protocol, "simulated scan protocol")->capture_default_str();
  cmd->add_option("--seed", sim.seed, "simulated scan seed")->capture_default_str();
  cmd->add_option("--sim-frames", sim.frames, "frames the simulated scan lasts (default: the protocol's)");
  cmd->add_option("--frame-rate", sim.frame_rate_hz, "simulated frames per second")->capture_default_str();
  cmd->add_option("--latency", sim.latency_s, "simulated video-tracker latency, s")->capture_default_str();
  cmd->add_option("--noise-pos", sim.noise_position_mm, "simulated tracker noise, mm RMS")
      ->capture_default_str();
  cmd->add_option("--noise-rot", sim.noise_rotation_deg, "simulated tracker noise, degrees RMS")
      ->capture_default_str();
  cmd->add_option("--max-inclination", sim.max_inclination_deg,
                  "simulated: largest inclination of the beam to the vertical, degrees")
      ->capture_default_str();
  cmd->add_option("--specular-width", sim.echo.specular_width_deg,
                  "simulated: a wall's specular width, degrees; larger: a roughened floor")
      ->capture_default_str();
  cmd->add_option("--tilt-range", sim.tilt_range_deg, "simulated: peak-to-peak tilt, degrees")
      ->capture_default_str();
  cmd->add_option("--rock-range", sim.rock_range_deg, "simulated: peak-to-peak rocking, degrees")
      ->capture_default_str();
  cmd->add_option("--width", sim.width, "simulated image width")->capture_default_str();
  cmd->add_option("--height", sim.height, "simulated image height")->capture_default_str();
  cmd->add_flag("--moving-phantom", sim.moving_phantom,
                "the simulated phantom carries a sensor: PhantomToTracker in every frame");
  cmd->add_option("--playback", source.playback, "replay a recorded .igs.mha at its timing");
  cmd->add_option("--poses-only", source.poses_only,
                  "a frame for every sample of this tool, no images (a pivot: StylusToTracker)");
  cmd->add_option("--speed", source.speed, "simulated/playback speed (1: real time)")->capture_default_str();
  cmd->add_option("--frames", args->frames, "stop after N frames");
  cmd->add_option("--duration", args->duration, "stop after S seconds of frames");
  cmd->add_option("--out", args->out, "the sequence to write, S.igs.mha");
  cmd->add_flag("--on-trigger", args->on_trigger,
                "record one frame per trigger (Enter key, --pedal) instead of continuously");
  cmd->add_option("--pedal", source.pedal, "USB foot pedal VID:PID (hex) as the trigger");
  cmd->add_option("--pedal-button", source.pedal_button, "pedal button that captures (0: any)")
      ->capture_default_str();
  cmd->add_option("--pedal-layout", source.pedal_layout,
                  "report layout bits:BYTE:MASK,... or keys:BYTE:CODE,... (default: the known one)");
  cmd->add_flag("--list-hid", args->list_hid, "list HID devices and known pedal layouts, then exit");
  AcquisitionOptions& acq = args->acquisition;
  cmd->add_option("--video-offset", acq.video_time_offset_s,
                  "seconds added to video timestamps before pairing (uscal temporal-calibrate)")
      ->capture_default_str();
  cmd->add_option("--max-pose-gap", acq.max_pose_gap_s,
                  "a pose farther than this in time from the image is INVALID, s")
      ->capture_default_str();
  LiveRecordArguments& live = args->live;
  cmd->add_option("--live-calibrate", live.phantom,
                  "calibrate while recording: single-wall, cambridge, wire, three-wire or "
                  "cross-wire (docs/live-calibration.md)");
  cmd->add_option("--phantom-def", live.phantom_def,
                  "live wire: the definition with N patterns (JSON or PLUS config; n-wire); "
                  "also the simulated wire phantom");
  cmd->add_option("--config", live.config,
                  "live wire: a PLUS device-set configuration (phantom, segmentation, "
                  "Phantom->Reference)");
  cmd->add_option("--spacing", live.spacing,
                  "live wire: approximate pixel spacing, mm/pixel (default: the config's, or "
                  "the simulated probe's)");
  cmd->add_flag("--confirm-all", live.confirm_all,
                "live cross-wire: confirm every suggestion (tests and demos, no person)");
  cmd->add_option("--target-mm", live.target_mm,
                  "live: good enough below this predicted corner precision, mm")
      ->capture_default_str();
  cmd->add_option("--max-condition", live.max_condition,
                  "live: ... and below this scaled condition number")
      ->capture_default_str();
  cmd->add_flag("--stop-when-good", live.stop_when_good, "live: stop the recording when good enough");
  cmd->add_flag("--near-edge-echo", live.near_edge_echo,
                "live: estimate the wall's echo offset toward the probe with the calibration "
                "(calibrate --near-edge-echo)");
  cmd->add_option("--near-edge-half-width", live.near_edge_half_width_mm,
                  "live: ... with this known effective elevational half-width, mm "
                  "(calibrate --near-edge-half-width)");
  cmd->add_option("--solve-every", live.solve_every, "live: solve after this many new frames with lines")
      ->capture_default_str();
  cmd->add_option("--solve-every-s", live.solve_every_s, "live: ... or after this many seconds")
      ->capture_default_str();
  AddRoiFlags(cmd, &live.roi);
  cmd->add_option("--calibration-out", live.calibration_out, "live: the final calibration, CAL.xml");
  cmd->add_option("--report", live.report, "live: the final status and calibration report, R.json");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunRecord(*args); });
  });
}

}  // namespace uscal::cli
