#pragma once
// The timing machinery of the frame benchmarks (bench detect-lines, bench segment-wires):
// frames per second on a number of threads, the fastest of several rounds, and the cost of
// reading every pixel once as the yardstick.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include "core/data/gray_image.h"
#include "core/data/tracked_frame.h"

namespace uscal::cli {

// Frames per second, per second of wall-clock time and per second of the measuring threads'
// CPU time (which time spent waiting for a core does not distort).
struct Rate {
  double per_wall_s = 0;
  double per_cpu_s = 0;
};

// CPU time of the calling thread, seconds.
double ThreadCpuSeconds();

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

// A batch job run over `images` as many times as a round allows: run_over(source) builds the
// job on `source` (which yields the images in order, then false) and runs it.
template <typename RunOver>
Rate BatchFramesPerSecond(const std::vector<GrayImage>& images, double seconds, RunOver run_over) {
  return FastestRound(seconds, [&](double round_seconds) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    size_t done = 0;
    while (std::chrono::duration<double>(Clock::now() - start).count() < round_seconds) {
      size_t next = 0;
      run_over([&](TrackedFrame* frame) {
        if (next >= images.size()) return false;
        frame->image = images[next++];
        return true;
      });
      done += images.size();
    }
    return Rate{done / std::chrono::duration<double>(Clock::now() - start).count(), 0};
  });
}

// Every pixel once: the sum of all bytes (kept, so the compiler cannot drop the reads). An
// optimised read, so that "no more than one full read" is a fair bar.
void ReadEveryPixel(const GrayImage& image);

}  // namespace uscal::cli
