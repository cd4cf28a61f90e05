// uscal bench detect-lines: how fast Prager's line detector runs on 820 x 616 frames with
// n = 40 (issue 5: at least 2000 frames/s on one core, no more than one full read of the
// frame, near-linear scaling with threads). Uses the water-tank recording when it can be
// found (a FILE argument, or shared/data/ beside an ancestor of the working directory), else
// simulated 820 x 616 Cambridge frames. Frames are decoded into memory first: the figures
// are the detector's, not the decompressor's.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "app/cli/bench.h"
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
    options.phantom = Phantom::kCambridge;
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

// Frames per second, per second of wall-clock time and per second of the measuring threads'
// CPU time (which time spent waiting for a core does not distort).
struct Rate {
  double per_wall_s = 0;
  double per_cpu_s = 0;
};

double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

// The fastest of kRounds rounds of `round` (which runs for at least the time it is given and
// returns its rate). On a shared machine other jobs only ever add time, so the fastest round
// is the nearest to the code's own cost; every figure of the run is measured this way, so
// their ratios compare like with like.
constexpr int kRounds = 5;
template <typename Round>
Rate FastestRound(double seconds, Round round) {
  Rate best;
  for (int i = 0; i < kRounds; ++i) {
    const Rate rate = round(seconds / kRounds);
    if (rate.per_wall_s > best.per_wall_s) best = rate;
  }
  return best;
}

// `per_frame(i)` for frames i = 0, 1, ... (modulo `frames`) on `threads` threads that take
// the next frame from one shared counter as they finish one, as a work queue does (a fixed
// split of the frames leaves a core idle while the other finishes its share).
template <typename PerFrame>
Rate FramesPerSecond(size_t frames, unsigned threads, double seconds, PerFrame per_frame) {
  using Clock = std::chrono::steady_clock;
  return FastestRound(seconds, [&](double round_seconds) {
    std::atomic<size_t> next{0};
    std::vector<double> cpu_seconds(threads, 0.0);
    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration<double>(round_seconds);
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        const double cpu_start = ThreadCpuSeconds();
        while (Clock::now() < deadline) per_frame(next.fetch_add(1) % frames);
        cpu_seconds[t] = ThreadCpuSeconds() - cpu_start;
      });
    }
    for (std::thread& thread : pool) thread.join();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    double cpu = 0;
    for (double c : cpu_seconds) cpu += c;
    // next counts the frames taken, each of which was finished before its thread stopped.
    const double done = static_cast<double>(next.load());
    return Rate{done / elapsed, done / cpu};
  });
}

// Every pixel once: the sum of all bytes (kept, so the compiler cannot drop the reads). An
// optimised read, so that "no more than one full read" is a fair bar: SSE2's sum of absolute
// differences adds 16 bytes per instruction (a plain byte loop widened to 64 bits is limited
// by the widening, at half this speed, not by memory).
std::atomic<uint64_t> g_byte_sum{0};
void ReadEveryPixel(const GrayImage& image) {
  const uint8_t* p = image.data();
  const size_t n = image.size_bytes();
  size_t i = 0;
  uint64_t sum = 0;
#if defined(__SSE2__)
  __m128i wide = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) {
    const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
    wide = _mm_add_epi64(wide, _mm_sad_epu8(bytes, _mm_setzero_si128()));
  }
  sum = static_cast<uint64_t>(_mm_cvtsi128_si64(wide)) +
        static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(wide, wide)));
#endif
  for (; i < n; ++i) sum += p[i];
  g_byte_sum += sum;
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
    return FastestRound(args.seconds, [&](double round_seconds) {
      using Clock = std::chrono::steady_clock;
      const auto start = Clock::now();
      size_t done = 0;
      while (std::chrono::duration<double>(Clock::now() - start).count() < round_seconds) {
        size_t next = 0;
        LineDetectionJob job(job_options, width, height, [&](TrackedFrame* frame) {
          if (next >= images.size()) return false;
          frame->image = images[next++];
          return true;
        });
        job.Run(nullptr);
        done += images.size();
      }
      return Rate{done / std::chrono::duration<double>(Clock::now() - start).count(), 0};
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
