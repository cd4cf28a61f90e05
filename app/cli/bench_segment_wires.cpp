// uscal bench segment-wires: how fast the automatic wire-dot segmentation runs on the fCal 2.0
// calibration recording (820 x 616, three N patterns; issue 17: at least 500 frames/s on one
// core, near-linear scaling with threads), beside the cost of reading each frame once. Frames
// are decoded into memory first: the figures are the segmentation's, not the decompressor's.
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
#include "core/segmentation/wire_phantom_setup.h"
#include "core/segmentation/wire_segmentation_job.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

constexpr const char* kCalibrationRecording = "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha";
constexpr const char* kConfiguration = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";

struct BenchSegmentWiresArguments {
  std::string file;
  std::string config;
  double seconds = 1.0;  // least time per figure
};

int RunBench(const BenchSegmentWiresArguments& args) {
  const std::string path = args.file.empty() ? FindSharedData(kCalibrationRecording) : args.file;
  const std::string config = args.config.empty() ? FindSharedData(kConfiguration) : args.config;
  if (path.empty() || config.empty()) {
    throw InputError(std::string("bench segment-wires: give FILE and --config (shared/data/") +
                     kCalibrationRecording + " and " + kConfiguration + " were not found)");
  }
  const WirePhantomSetup setup = LoadWirePhantomSetup(config);
  const TrackedSequence sequence = ReadSequenceMetafile(path);
  std::vector<GrayImage> images;
  for (const TrackedFrame& frame : sequence.frames) {
    if (frame.image_ok && !frame.image.empty()) images.push_back(frame.image);
  }
  if (images.empty()) throw InputError(path + ": no images to segment");
  const int width = images.front().width(), height = images.front().height();
  const WireSegmenter segmenter(setup.phantom, setup.parameters, width, height);
  int segmented = 0;
  {
    WireDotFinderBuffers buffers;
    for (const GrayImage& image : images) segmented += segmenter.Segment(image, &buffers).ok();
  }

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const auto read = [&](size_t i) { ReadEveryPixel(images[i]); };
  const auto segment = [&](size_t i) {
    thread_local WireDotFinderBuffers buffers;
    segmenter.Segment(images[i], &buffers);
  };
  const Rate read_one_thread = FramesPerSecond(images.size(), 1, args.seconds, read);
  const Rate one_thread = FramesPerSecond(images.size(), 1, args.seconds, segment);
  const Rate all_threads = FramesPerSecond(images.size(), threads, args.seconds, segment);
  // The whole batch controller (reader thread, bounded queue, workers, results in order).
  const auto batch_job = [&](int workers) {
    WireSegmentationJobOptions options;
    options.threads = workers;
    return BatchFramesPerSecond(images, args.seconds, [&](FrameSource frames) {
      WireSegmentationJob(segmenter, options, std::move(frames)).Run(nullptr);
    });
  };
  const Rate batch_one_worker = batch_job(1);
  const Rate batch = batch_job(static_cast<int>(threads));

  std::printf("source: %s\n", path.c_str());
  PrintFigure("frames", static_cast<double>(images.size()), "");
  PrintFigure("width", width, "px");
  PrintFigure("height", height, "px");
  PrintFigure("patterns", static_cast<double>(setup.phantom.patterns.size()), "");
  PrintFigure("morphology_reduction", segmenter.setup().scale, "x");
  PrintFigure("segmented", segmented, "frames");
  PrintFigure("threads", threads, "");
  PrintFigure("read_only_frames_per_s", read_one_thread.per_wall_s, "frames/s");
  PrintFigure("frames_per_s_1_thread", one_thread.per_wall_s, "frames/s");
  PrintFigure("frames_per_s_all_threads", all_threads.per_wall_s, "frames/s");
  PrintFigure("batch_job_frames_per_s_1_worker", batch_one_worker.per_wall_s, "frames/s");
  PrintFigure("batch_job_frames_per_s_all_threads", batch.per_wall_s, "frames/s");
  PrintFigure("segment_cost_in_full_reads", read_one_thread.per_wall_s / one_thread.per_wall_s,
              "reads");
  PrintFigure("thread_scaling", all_threads.per_wall_s / one_thread.per_wall_s, "x");
  PrintFigure("batch_job_thread_scaling", batch.per_wall_s / batch_one_worker.per_wall_s, "x");
  // Per second of the measuring threads' CPU time: without the time spent waiting for a core.
  PrintFigure("frames_per_cpu_s_1_thread", one_thread.per_cpu_s, "frames/s");
  PrintFigure("frames_per_cpu_s_all_threads", all_threads.per_cpu_s, "frames/s");
  return kExitOk;
}

}  // namespace

void AddBenchSegmentWires(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchSegmentWiresArguments>();
  CLI::App* cmd =
      bench.add_subcommand("segment-wires", "wire-dot segmentation frames per second (fCal 2.0)");
  cmd->add_option("FILE", args->file,
                  "sequence to use (default: the fCal 2.0 calibration recording)");
  cmd->add_option("--config", args->config, "PLUS configuration (default: the fCal 2.0 one)");
  cmd->add_option("--seconds", args->seconds, "least time per figure")->capture_default_str();
  cmd->callback(
      [args, exit_code] { *exit_code = RunReportingErrors([&] { return RunBench(*args); }); });
}

}  // namespace uscal::cli
