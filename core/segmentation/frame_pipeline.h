#pragma once
// The streaming machinery of the per-frame batch jobs (line detection, wire segmentation;
// architecture.md "Long jobs"): frames are pulled one at a time from a FrameSource on the
// calling thread and handed through a bounded queue to a pool of worker threads, so a long
// sequence never has to be in memory decompressed. Each frame's result depends only on that
// frame, so the results, kept in frame order, are the same for any number of threads.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/data/tracked_frame.h"
#include "core/segmentation/bounded_queue.h"
#include "core/util/job_control.h"

namespace uscal {

// Fills the next frame; false after the last one. May throw (InputError on a corrupt file).
using FrameSource = std::function<bool(TrackedFrame*)>;

struct FramePipelineSettings {
  int workers = 1;
  int queue_frames = 0;  // decoded frames allowed to wait; 0: two per worker
  std::string progress_label;
  int64_t total_frames = 0;  // for progress only (0 when unknown)
};

// The settings every per-frame batch job takes.
struct FrameJobOptions {
  int threads = 0;       // worker threads; 0: one per hardware thread
  int queue_frames = 0;  // decoded frames allowed to wait; 0: two per worker
  // When set, one PNG per frame, "<overlay_dir>/frame_0000.png". The folder must exist.
  std::string overlay_dir;

  bool IsValid(std::string* why) const;
  int WorkerCount() const;
  FramePipelineSettings Settings(const std::string& progress_label, int64_t total_frames) const;
  // <overlay_dir>/frame_0012.png.
  std::string OverlayPath(int frame) const;
};

// " (no_pattern 3, too_few_dots 1)", or "" when there are no counts: the reasons of a job's
// brief report.
std::string CountsText(const std::map<std::string, int>& counts);

template <typename Result>
struct FramePipelineOutput {
  bool cancelled = false;
  // One per frame in frame order; after a cancel, the frames finished in one unbroken run
  // from the first.
  std::vector<Result> results;
};

// Runs process(index, frame) on every frame of `source` on settings.workers threads. Rethrows
// what the source or `process` threw, after stopping the workers.
template <typename Result>
FramePipelineOutput<Result> RunFramePipeline(
    const FrameSource& source, const FramePipelineSettings& settings,
    const std::function<Result(int index, const TrackedFrame& frame)>& process,
    JobControl* control) {
  const int workers = std::max(1, settings.workers);
  struct Item {
    int index = 0;
    TrackedFrame frame;
  };
  BoundedQueue<Item> queue(settings.queue_frames > 0 ? settings.queue_frames : 2 * workers);
  std::mutex mutex;  // guards results, finished and failure
  std::vector<Result> results;
  std::vector<char> finished;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  std::atomic<int64_t> completed{0};
  auto fail = [&](std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure) failure = error;
    stop = true;
  };
  auto work = [&] {
    Item item;
    while (queue.Pop(&item)) {
      if (stop || Cancelled(control)) continue;  // drain the queue without working
      try {
        Result result = process(item.index, item.frame);
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (results.size() <= static_cast<size_t>(item.index)) {
            results.resize(item.index + 1);
            finished.resize(item.index + 1, 0);
          }
          results[item.index] = std::move(result);
          finished[item.index] = 1;
        }
        ReportProgress(control, settings.progress_label, ++completed, settings.total_frames);
      } catch (...) {
        fail(std::current_exception());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < workers; ++i) pool.emplace_back(work);

  // The calling thread reads (and inflates) frames; the queue's capacity bounds how far it
  // runs ahead of the workers.
  try {
    for (int index = 0; !stop && !Cancelled(control); ++index) {
      Item item;
      item.index = index;
      if (!source(&item.frame)) break;
      if (!queue.Push(std::move(item))) break;
    }
  } catch (...) {
    fail(std::current_exception());
  }
  queue.Close();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);

  FramePipelineOutput<Result> output;
  output.cancelled = Cancelled(control);
  size_t count = 0;
  while (count < finished.size() && finished[count]) ++count;
  results.resize(count);
  output.results = std::move(results);
  return output;
}

}  // namespace uscal
