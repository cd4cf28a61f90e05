// uscal bench detect-lines: how fast Prager's line detector runs on 820 x 616 frames with
// n = 40 (issue 5: at least 2000 frames/s on one core, no more than one full read of the
// frame, near-linear scaling with threads). Uses the water-tank recording when it can be
// found (a FILE argument, or shared/data/ beside an ancestor of the working directory), else
// simulated 820 x 616 Cambridge frames. Frames are decoded into memory first: the figures
// are the detector's, not the decompressor's.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/bench_timing.h"
#include "app/cli/exit_codes.h"
#include "core/io/sequence_metafile.h"
#include "core/segmentation/line_detection_job.h"
#include "core/segmentation/line_detector.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct BenchDetectLinesArguments {
  std::string file;
  int num_scan_lines = 40;
  double seconds = 1.0;  // least time per figure
};

std::vector<GrayImage> LoadFrames(const std::string& path, std::string* source) {
  std::vector<GrayImage> images;
  if (!path.empty()) {
    TrackedSequence sequence = ReadSequenceMetafile(path);
    for (const TrackedFrame& frame : sequence.frames) images.push_back(frame.image);
    *source = path;
  } else {
    SimulationOptions options;
    options.phantom = SimulatedPhantom::kCambridge;
    options.frames = 201;
    options.width = 820;
    options.height = 616;
    SimulatedScan scan = Simulate(options);
    for (const TrackedFrame& frame : scan.sequence.frames) images.push_back(frame.image);
    *source = "simulated cambridge 820 x 616";
  }
  if (images.empty() || images.front().empty()) throw InputError(*source + ": no images to detect lines in");
  return images;
}

int RunBench(const BenchDetectLinesArguments& args) {
  std::string source;
  const std::string path = args.file.empty() ? FindWaterTank() : args.file;
  const std::vector<GrayImage> images = LoadFrames(path, &source);
  const int width = images.front().width(), height = images.front().height();

  LineDetectorOptions options;
  options.roi = RegionOfInterest::Rectangle(225, 40, 350, 510);  // the water tank's (PLUS's)
  options.num_scan_lines = args.num_scan_lines;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("bench detect-lines: " + why);
  if (!options.roi.FitsInImage(width, height)) {
    throw InputError("bench detect-lines: " + source + ": frames smaller than the ROI " + options.roi.description());
  }
  const LineDetector detector(options, width, height);
  int accepted = 0;
  for (const GrayImage& image : images) accepted += detector.Detect(image).accepted;

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const auto read = [&](size_t i) { ReadEveryPixel(images[i]); };
  const auto detect = [&](size_t i) { detector.Detect(images[i]); };
  const Rate read_one_thread = FramesPerSecond(images.size(), 1, args.seconds, read);
  const Rate read_all_threads = FramesPerSecond(images.size(), threads, args.seconds, read);
  const Rate one_thread = FramesPerSecond(images.size(), 1, args.seconds, detect);
  const Rate all_threads = FramesPerSecond(images.size(), threads, args.seconds, detect);
  // The whole batch controller (a reader thread, the bounded queue, `workers` workers,
  // results in order), run over the frames as many times as a round allows.
  const auto batch_job = [&](int workers) {
    LineDetectionJobOptions job_options;
    job_options.detector = options;
    job_options.threads = workers;
    return BatchFramesPerSecond(images, args.seconds, [&](FrameSource frames) {
      LineDetectionJob(job_options, width, height, std::move(frames)).Run(nullptr);
    });
  };
  const Rate batch_one_worker = batch_job(1);
  const Rate batch = batch_job(static_cast<int>(threads));

  std::printf("source: %s\n", source.c_str());
  PrintFigure("frames", static_cast<double>(images.size()), "");
  PrintFigure("width", width, "px");
  PrintFigure("height", height, "px");
  PrintFigure("n", options.num_scan_lines, "scan lines");
  PrintFigure("accepted", accepted, "frames");
  PrintFigure("threads", threads, "");
  PrintFigure("read_only_frames_per_s", read_one_thread.per_wall_s, "frames/s");
  PrintFigure("read_only_frames_per_s_all_threads", read_all_threads.per_wall_s, "frames/s");
  PrintFigure("frames_per_s_1_thread", one_thread.per_wall_s, "frames/s");
  PrintFigure("frames_per_s_all_threads", all_threads.per_wall_s, "frames/s");
  PrintFigure("batch_job_frames_per_s_1_worker", batch_one_worker.per_wall_s, "frames/s");
  PrintFigure("batch_job_frames_per_s_all_threads", batch.per_wall_s, "frames/s");
  PrintFigure("detect_cost_in_full_reads", read_one_thread.per_wall_s / one_thread.per_wall_s,
              "reads");
  PrintFigure("thread_scaling", all_threads.per_wall_s / one_thread.per_wall_s, "x");
  PrintFigure("batch_job_thread_scaling", batch.per_wall_s / batch_one_worker.per_wall_s, "x");
  // What the machine itself allows: the full read's own scaling with threads.
  PrintFigure("read_only_thread_scaling",
              read_all_threads.per_wall_s / read_one_thread.per_wall_s, "x");
  // Per second of CPU time of the measuring thread: the same figures without the time the
  // thread waited for a core.
  PrintFigure("read_only_frames_per_cpu_s", read_one_thread.per_cpu_s, "frames/s");
  PrintFigure("frames_per_cpu_s_1_thread", one_thread.per_cpu_s, "frames/s");
  PrintFigure("detect_cost_in_full_reads_cpu", read_one_thread.per_cpu_s / one_thread.per_cpu_s,
              "reads");
  return kExitOk;
}

}  // namespace

void AddBenchDetectLines(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchDetectLinesArguments>();
  CLI::App* cmd = bench.add_subcommand("detect-lines", "line detection frames per second (820 x 616, n = 40)");
  cmd->add_option("FILE", args->file, "sequence to use (default: the water-tank recording, else simulated)");
  cmd->add_option("--n", args->num_scan_lines, "scan lines")->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "least time per figure")->capture_default_str();
  cmd->callback([args, exit_code] { *exit_code = RunReportingErrors([&] { return RunBench(*args); }); });
}

}  // namespace uscal::cli
