#include "core/segmentation/line_detection_job.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/segmentation/bounded_queue.h"
#include "core/segmentation/line_detector.h"
#include "core/segmentation/line_overlay.h"

namespace uscal {
namespace {

std::string OverlayPath(const std::string& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04d.png", frame);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

bool LineDetectionJobOptions::IsValid(std::string* why) const {
  if (!detector.IsValid(why)) return false;
  if (threads < 0) return *why = "threads must be >= 0 (0: one per hardware thread)", false;
  if (queue_frames < 0) return *why = "queue_frames must be >= 0 (0: two per worker)", false;
  return true;
}

int LineDetectionJobOptions::WorkerCount() const {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

LineRecords LineDetectionJobReport::ToLineRecords() const {
  LineRecords records;
  for (size_t i = 0; i < detections.size(); ++i) {
    records.push_back(detections[i].ToLineRecord(static_cast<int>(i)));
  }
  return records;
}

std::string LineDetectionJobReport::BriefReport() const {
  std::ostringstream out;
  const int frames = static_cast<int>(detections.size());
  out << frames << " frames: " << accepted << " accepted, " << frames - accepted << " rejected";
  if (!rejected_by_reason.empty()) {
    out << " (";
    for (auto it = rejected_by_reason.begin(); it != rejected_by_reason.end(); ++it) {
      out << (it == rejected_by_reason.begin() ? "" : ", ") << it->first << " " << it->second;
    }
    out << ")";
  }
  if (cancelled) out << "; cancelled";
  return out.str();
}

std::string LineDetectionJobReport::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  for (size_t i = 0; i < detections.size(); ++i) {
    out << "frame " << i << ": " << detections[i].BriefReport() << "\n";
  }
  return out.str();
}

LineDetectionJob::LineDetectionJob(LineDetectionJobOptions options, int width, int height,
                                   FrameSource source, int64_t total_frames)
    : options_(std::move(options)),
      width_(width),
      height_(height),
      source_(std::move(source)),
      total_frames_(total_frames) {}

LineDetectionJobReport LineDetectionJob::Run(JobControl* control) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("line detection job: " + why);
  const LineDetector detector(options_.detector, width_, height_);
  const int workers = options_.WorkerCount();

  struct Item {
    int index = 0;
    TrackedFrame frame;
  };
  BoundedQueue<Item> queue(options_.queue_frames > 0 ? options_.queue_frames : 2 * workers);
  std::mutex mutex;  // guards results, finished and failure
  std::vector<LineDetection> results;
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
        LineDetection detection = detector.Detect(item.frame.image_ok ? item.frame.image : GrayImage());
        if (!options_.overlay_dir.empty()) {
          WritePng(DrawLineOverlay(item.frame.image, options_.detector.roi, detection,
                                   "frame " + std::to_string(item.index)),
                   OverlayPath(options_.overlay_dir, item.index));
        }
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (results.size() <= static_cast<size_t>(item.index)) {
            results.resize(item.index + 1);
            finished.resize(item.index + 1, 0);
          }
          results[item.index] = std::move(detection);
          finished[item.index] = 1;
        }
        ReportProgress(control, "detecting lines", ++completed, total_frames_);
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
      if (!source_(&item.frame)) break;
      if (!queue.Push(std::move(item))) break;
    }
  } catch (...) {
    fail(std::current_exception());
  }
  queue.Close();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);

  LineDetectionJobReport report;
  report.cancelled = Cancelled(control);
  // After a cancel, the frames finished in one unbroken run from the first.
  size_t count = 0;
  while (count < finished.size() && finished[count]) ++count;
  results.resize(count);
  report.detections = std::move(results);
  for (const LineDetection& detection : report.detections) {
    if (detection.accepted) {
      ++report.accepted;
    } else {
      ++report.rejected_by_reason[detection.reason];
    }
  }
  return report;
}

}  // namespace uscal
