// uscal bench live: the live calibration of issue 20 on the simulated device pair in real
// time (820 x 616 at 30 frames/s by default), measured in the studio's real Live tab: this
// command runs `uscal-studio --bench-live` (app/studio_demo/live_bench.h) as a child on the
// platform asked for (a private Xvfb screen, Qt's offscreen platform, or the current
// display), so the CLI links no Qt, and passes its figures on: the frames shown (repaints
// of the live image that put a new frame on screen), frames arrived, recorded and observed
// (none may be lost), solves per second, the latency from a frame's arrival to its
// segmentation and to its use in a solve, and the GUI thread's longest stall.
// --pipeline-only measures the same pipeline in this process without a window (what
// `uscal record --live-calibrate` runs): frames processed per second instead of shown.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/io/sequence_metafile.h"
#include "core/session/live_calibration_component.h"
#include "core/session/thread_job_runner.h"
#include "core/util/errors.h"
#include "devices/acquisition_component.h"
#include "devices/device_set.h"

namespace uscal::cli {
namespace {

struct BenchLiveArguments {
  std::string phantom = "cambridge";
  double seconds = 20;
  double frame_rate = 30;
  int width = 820, height = 616;
  std::string platform = "xvfb";  // xvfb, offscreen or current
  std::string studio;             // "": uscal-studio beside this executable
  bool pipeline_only = false;
};

// The studio of this build or installation: beside this executable.
std::string StudioBesideThisProgram() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path studio = self.parent_path() / "uscal-studio";
  return !error && std::filesystem::exists(studio) ? studio.string() : std::string();
}

double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double one_minute = 0;
  in >> one_minute;
  return one_minute;
}

// Runs `uscal-studio --bench-live` on the platform asked for; its figures go straight to
// this process's stdout. Returns its exit code.
int RunStudioBench(const BenchLiveArguments& args) {
  const std::string studio = args.studio.empty() ? StudioBesideThisProgram() : args.studio;
  if (studio.empty()) {
    throw InputError("bench live: no uscal-studio beside this uscal (a build without the GUI?): "
                     "give --studio PATH, or --pipeline-only for the pipeline without a window");
  }
  if (!std::filesystem::exists(studio)) {
    throw InputError("bench live: --studio '" + studio + "': no such file");
  }
  if (args.platform != "xvfb" && args.platform != "offscreen" && args.platform != "current") {
    throw InputError("bench live: --platform '" + args.platform +
                     "' is not xvfb, offscreen or current");
  }
  std::vector<std::string> command;
  if (args.platform == "xvfb") {
    // The screen of the documentation's screenshots: the window at its usual 1600 x 1000.
    command = {"xvfb-run", "-a", "-s", "-screen 0 1600x1000x24"};
  }
  char number[64];
  const auto text = [&number](double value) {
    std::snprintf(number, sizeof number, "%g", value);
    return std::string(number);
  };
  command.insert(command.end(),
                 {studio, "--bench-live", "--bench-phantom", args.phantom, "--bench-seconds",
                  text(args.seconds), "--bench-frame-rate", text(args.frame_rate),
                  "--bench-size", std::to_string(args.width) + "x" + std::to_string(args.height)});
  PrintFigure("load_average_1min", LoadAverage(), "");
  PrintFigure("processors", std::thread::hardware_concurrency(), "");
  std::fflush(stdout);
  std::vector<char*> argv;
  for (std::string& part : command) argv.push_back(part.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError("bench live: fork failed");
  if (pid == 0) {
    if (args.platform == "offscreen") ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "bench live: cannot run %s\n", argv[0]);
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) throw InputError("bench live: waitpid failed");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw InputError("bench live: could not run " + command.front() +
                     (args.platform == "xvfb"
                          ? " (is xvfb installed? --platform offscreen needs no X server)"
                          : std::string()));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

double Max(const std::vector<double>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

int RunPipelineBench(const BenchLiveArguments& args) {
  DeviceSetOptions source;
  source.simulated = args.phantom;
  source.simulation.frames = static_cast<int>(args.seconds * args.frame_rate);
  source.simulation.frame_rate_hz = args.frame_rate;
  source.simulation.width = args.width;
  source.simulation.height = args.height;
  const SimulationOptions simulation = SimulationFor(source);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("uscal-bench-live-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct RemoveDir {
    std::filesystem::path path;
    ~RemoveDir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  } remove_dir{dir};

  ThreadJobRunner runner(2);
  std::mutex arrivals_mutex;
  std::vector<double> arrival_s;  // per recorded frame, when the acquisition handed it over
  std::vector<double> segment_latency_s, solve_latency_s;
  double last_segmented_s = 0;
  LiveCalibrationEvents events;
  events.frame_segmented = [&](const LiveSegmentedFrame& frame) {
    last_segmented_s = Now();
    std::lock_guard<std::mutex> lock(arrivals_mutex);
    segment_latency_s.push_back(last_segmented_s - arrival_s[static_cast<size_t>(frame.index)]);
  };
  events.status_changed = [&](const LiveCalibrationStatus& status) {
    solve_latency_s.push_back(status.latency_s);
  };
  LiveCalibrationComponent live(&runner, events);
  LiveCalibrationOptions options = LiveCalibrationOptions::For(simulation.phantom);
  options.observations_path = (dir / "S.lines.csv").string();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("bench live: " + why);
  live.RequestSetOptions(options);
  live.RequestStart();

  std::atomic<bool> ended{false};
  AcquisitionObserver observer;
  observer.on_recorded = [&](const TrackedFrame& frame, long long) {
    {
      std::lock_guard<std::mutex> lock(arrivals_mutex);
      arrival_s.push_back(Now());
    }
    runner.PostToOwner([&live, frame] { live.RequestAddFrame(frame); });
  };
  observer.on_transition = [&](AcquisitionState from, AcquisitionInput, AcquisitionState to) {
    if (from == AcquisitionState::kRecording && to != AcquisitionState::kRecording) ended = true;
  };
  std::fprintf(stderr, "bench live: simulating %d frames of %d x %d, then %.0f s in real time\n",
               simulation.FrameCount(), args.width, args.height, args.seconds);
  AcquisitionComponent acquisition(ForDeviceSet(source, {}), MakeDeviceSet(source), observer);
  acquisition.RequestConnect();
  if (acquisition.WaitForState({AcquisitionState::kConnected, AcquisitionState::kConnectionFailed},
                               600) != AcquisitionState::kConnected) {
    throw InputError("bench live: the simulated source did not connect");
  }
  RecordingOptions recording;
  recording.path = (dir / "S.igs.mha").string();
  acquisition.RequestStartRecording(recording);
  while (!ended.load()) runner.RunPosted(0.02);
  while (runner.RunPosted(0.05) > 0) {
  }
  live.RequestStop();
  while (live.state() != LiveState::kStopped) runner.RunPosted(0.05);

  const LiveCalibrationStatus& status = live.status();
  // What the file holds, read back: the recording's own count.
  const long long recorded = static_cast<long long>(
      ReadSequenceMetafileWithoutPixels(recording.path).frames.size());
  const double span_s = arrival_s.empty() ? 0 : last_segmented_s - arrival_s.front();
  PrintFigure("image_width", args.width, "pixels");
  PrintFigure("image_height", args.height, "pixels");
  PrintFigure("source_frame_rate", args.frame_rate, "frames/s");
  PrintFigure("frames_arrived", static_cast<double>(arrival_s.size()), "frames");
  PrintFigure("frames_recorded", static_cast<double>(recorded), "frames");
  PrintFigure("frames_observed", static_cast<double>(status.frames_segmented), "frames");
  PrintFigure("frames_lost", static_cast<double>(recorded - status.frames_segmented), "frames");
  PrintFigure("frames_processed_per_s", span_s > 0 ? status.frames_segmented / span_s : 0,
              "frames/s");
  PrintFigure("solves", status.solves_done, "");
  PrintFigure("solves_per_s", span_s > 0 ? status.solves_done / span_s : 0, "solves/s");
  PrintFigure("segmentation_latency_mean", 1000 * Mean(segment_latency_s), "ms");
  PrintFigure("segmentation_latency_max", 1000 * Max(segment_latency_s), "ms");
  PrintFigure("solve_latency_mean", 1000 * Mean(solve_latency_s), "ms");
  PrintFigure("solve_latency_max", 1000 * Max(solve_latency_s), "ms");
  PrintFigure("final_precision", status.precision_mm.value_or(0), "mm");
  PrintFigure("final_condition", status.scaled_condition, "");
  return kExitOk;
}

}  // namespace

void AddBenchLive(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchLiveArguments>();
  CLI::App* cmd = bench.add_subcommand(
      "live", "live calibration of the simulated source in real time in the studio's Live tab: "
              "frames/s shown, solves/s, latency");
  cmd->add_option("--phantom", args->phantom, "single-wall or cambridge")->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "length of the live scan")->capture_default_str();
  cmd->add_option("--frame-rate", args->frame_rate, "frames per second")->capture_default_str();
  cmd->add_option("--width", args->width, "image width")->capture_default_str();
  cmd->add_option("--height", args->height, "image height")->capture_default_str();
  cmd->add_option("--platform", args->platform,
                  "where the studio runs: xvfb (a private X server), offscreen (Qt's) or "
                  "current (this $DISPLAY)")
      ->capture_default_str();
  cmd->add_option("--studio", args->studio, "the uscal-studio to run (default: beside uscal)");
  cmd->add_flag("--pipeline-only", args->pipeline_only,
                "no window: the acquisition and live calibration in this process");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors(
        [&] { return args->pipeline_only ? RunPipelineBench(*args) : RunStudioBench(*args); });
  });
}

}  // namespace uscal::cli
