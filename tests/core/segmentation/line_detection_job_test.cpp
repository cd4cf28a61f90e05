#include "core/segmentation/line_detection_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/segmentation/line_detector.h"
#include "core/util/errors.h"
#include "tests/core/segmentation/synthetic_images.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::DrawSyntheticLineImage;
using testing::SyntheticLineImage;

constexpr int kWidth = 400, kHeight = 300;

LineDetectionJobOptions SmallOptions(int threads) {
  LineDetectionJobOptions options;
  options.detector.roi = RegionOfInterest::Rectangle(20, 20, 360, 260);
  options.threads = threads;
  return options;
}

// Frames with a line at varying heights; every seventh shows none, frame 3 is INVALID.
std::vector<TrackedFrame> MakeFrames(int count) {
  std::vector<TrackedFrame> frames(count);
  for (int i = 0; i < count; ++i) {
    SyntheticLineImage spec;
    spec.width = kWidth;
    spec.height = kHeight;
    spec.seed = 100 + i;
    spec.edge_from = {0, 80.0 + 5 * i};
    spec.edge_to = {399, 120.0 + 3 * i};
    spec.draw_band = i % 7 != 6;
    frames[i].image = DrawSyntheticLineImage(spec);
    frames[i].image_ok = i != 3;
  }
  return frames;
}

FrameSource SourceOf(const std::vector<TrackedFrame>& frames, std::atomic<int>* read = nullptr) {
  auto next = std::make_shared<size_t>(0);
  return [&frames, next, read](TrackedFrame* frame) {
    if (*next >= frames.size()) return false;
    *frame = frames[(*next)++];
    if (read != nullptr) ++*read;
    return true;
  };
}

TEST(LineDetectionJobTest, ResultsAreInFrameOrderAndTheSameForAnyThreadCount) {
  const std::vector<TrackedFrame> frames = MakeFrames(40);
  const LineDetector detector(SmallOptions(1).detector, kWidth, kHeight);
  LineRecords reference;
  for (int threads : {1, 2, 4}) {
    LineDetectionJob job(SmallOptions(threads), kWidth, kHeight, SourceOf(frames), 40);
    const LineDetectionJobReport report = job.Run(nullptr);
    ASSERT_FALSE(report.cancelled);
    ASSERT_EQ(report.detections.size(), 40u);
    const LineRecords records = report.ToLineRecords();
    for (int i = 0; i < 40; ++i) {
      EXPECT_EQ(records[i].frame, i);
      const LineDetection alone = detector.Detect(frames[i].image_ok ? frames[i].image : GrayImage());
      EXPECT_EQ(records[i].accepted, alone.accepted) << "frame " << i;
      EXPECT_EQ(records[i].x1, alone.end1.x()) << "frame " << i;
      EXPECT_EQ(records[i].y2, alone.end2.y()) << "frame " << i;
    }
    if (reference.empty()) reference = records;
    for (int i = 0; i < 40; ++i) {
      EXPECT_EQ(records[i].y1, reference[i].y1) << threads << " threads, frame " << i;
      EXPECT_EQ(records[i].consensus, reference[i].consensus);
      EXPECT_EQ(records[i].reason, reference[i].reason);
    }
    // 40 frames: 5 without a line (6, 13, 20, 27, 34) and the INVALID frame 3.
    EXPECT_EQ(report.accepted, 34) << report.FullReport();
    EXPECT_EQ(report.rejected_by_reason.at(kReasonNoImage), 1);
    EXPECT_EQ(report.rejected_by_reason.at(kReasonLowConsensus), 5);
    EXPECT_EQ(report.BriefReport(), "40 frames: 34 accepted, 6 rejected (low_consensus 5, no_image 1)");
  }
}

TEST(LineDetectionJobTest, StreamsWithABoundedNumberOfFramesInFlight) {
  const std::vector<TrackedFrame> frames = MakeFrames(30);
  std::atomic<int> read{0};
  std::atomic<int> most_in_flight{0};
  JobControl control([&](const JobProgress& progress) {
    // Frames read but not finished: waiting in the queue, being worked on, or being pushed.
    const int in_flight = read.load() - static_cast<int>(progress.done);
    most_in_flight = std::max(most_in_flight.load(), in_flight);
    EXPECT_EQ(progress.total, 30);
    EXPECT_EQ(progress.stage, "detecting lines");
  });
  LineDetectionJobOptions options = SmallOptions(2);
  options.queue_frames = 3;
  LineDetectionJob job(options, kWidth, kHeight, SourceOf(frames, &read), 30);
  const LineDetectionJobReport report = job.Run(&control);
  EXPECT_EQ(report.detections.size(), 30u);
  // Capacity 3 + one frame per worker + the one the reader holds (+1 for the frame just
  // finished whose progress is being reported).
  EXPECT_LE(most_in_flight.load(), 3 + 2 + 1 + 1);
}

TEST(LineDetectionJobTest, CancelKeepsTheFramesFinishedFromTheStart) {
  const std::vector<TrackedFrame> frames = MakeFrames(40);
  JobControl* control_pointer = nullptr;
  JobControl control([&](const JobProgress& progress) {
    if (progress.done >= 5) control_pointer->RequestCancel();
  });
  control_pointer = &control;
  LineDetectionJob job(SmallOptions(2), kWidth, kHeight, SourceOf(frames), 40);
  const LineDetectionJobReport report = job.Run(&control);
  EXPECT_TRUE(report.cancelled);
  EXPECT_GE(report.detections.size(), 1u);
  EXPECT_LT(report.detections.size(), 40u);
  EXPECT_NE(report.BriefReport().find("; cancelled"), std::string::npos);
}

TEST(LineDetectionJobTest, SourceErrorsComeBackFromRun) {
  const std::vector<TrackedFrame> frames = MakeFrames(10);
  auto inner = SourceOf(frames);
  int calls = 0;
  LineDetectionJob job(SmallOptions(2), kWidth, kHeight, [&](TrackedFrame* frame) {
    if (++calls == 6) ThrowInputError("broken.igs.mha", 0, "the pixel data is truncated");
    return inner(frame);
  });
  EXPECT_THROW(job.Run(nullptr), InputError);
}

TEST(LineDetectionJobTest, InvalidOptionsThrow) {
  LineDetectionJobOptions options = SmallOptions(-1);
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "threads must be >= 0 (0: one per hardware thread)");
  const std::vector<TrackedFrame> frames = MakeFrames(1);
  LineDetectionJob job(options, kWidth, kHeight, SourceOf(frames));
  EXPECT_THROW(job.Run(nullptr), std::invalid_argument);
  EXPECT_GE(SmallOptions(0).WorkerCount(), 1);
}

TEST(LineDetectionJobTest, WritesOneOverlayPerFrame) {
  const std::vector<TrackedFrame> frames = MakeFrames(4);
  LineDetectionJobOptions options = SmallOptions(2);
  options.overlay_dir = testing::TempDir("line_detection_job_overlays");
  LineDetectionJob job(options, kWidth, kHeight, SourceOf(frames));
  job.Run(nullptr);
  for (int i = 0; i < 4; ++i) {
    const std::string path = options.overlay_dir + "/frame_000" + std::to_string(i) + ".png";
    const cv::Mat png = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty()) << path;
    EXPECT_EQ(png.cols, kWidth);
    EXPECT_EQ(png.rows, kHeight);
  }
  options.overlay_dir = "/nonexistent-folder/overlays";
  LineDetectionJob failing(options, kWidth, kHeight, SourceOf(frames));
  EXPECT_THROW(failing.Run(nullptr), InputError);
}

}  // namespace
}  // namespace uscal
