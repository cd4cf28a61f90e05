#include "core/segmentation/wire_segmenter.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/segmentation/wire_segmentation_job.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// PLUS's fCal phantom 2.0: three N patterns 10 mm apart (the shared configuration's).
PhantomDefinition FCalPhantom() {
  PhantomDefinition phantom;
  phantom.name = "fCal 2.0";
  const double z[3] = {20, 10, 0};
  const double diagonal[3][2] = {{55, 35}, {35, 55}, {55, 40}};
  const double first_x[3] = {30, 30, 35};
  const char* names[3][3] = {{"7:G1_g1", "8:L1_h1", "9:M1_m1"},
                             {"4:G3_g3", "5:H3_l3", "6:M3_m3"},
                             {"1:H5_h5", "2:L5_i5", "3:M5_m5"}};
  for (int p = 0; p < 3; ++p) {
    phantom.wires.push_back({names[p][0], {first_x[p], 0, z[p]}, {first_x[p], 40, z[p]}});
    phantom.wires.push_back({names[p][1], {diagonal[p][0], 0, z[p]}, {diagonal[p][1], 40, z[p]}});
    phantom.wires.push_back({names[p][2], {60, 0, z[p]}, {60, 40, z[p]}});
    phantom.patterns.push_back({{3 * p, 3 * p + 1, 3 * p + 2}});
  }
  return phantom;
}

// One frame drawn in the test: an image plane through the phantom (pixels of `spacing` mm,
// u against phantom x, v down against phantom z, as PLUS's labelling expects), each wire's
// crossing drawn as a blurred ellipse on Rayleigh speckle, with a bright horizontal wall and
// some bright speckle clutter the morphology must remove.
struct SyntheticNWireFrame {
  GrayImage image;
  std::vector<Eigen::Vector2d> truth;  // per wire, pixels
};

SyntheticNWireFrame DrawFrame(const PhantomDefinition& phantom, double y_mm, double tilt_deg,
                              double roll_deg, uint64_t seed) {
  const int width = 820, height = 616;
  const double spacing = 0.078;
  // plane point (u, v) -> phantom: origin at u = 410, v = 60 above the top pattern.
  const double tilt = tilt_deg * 3.14159265358979 / 180, roll = roll_deg * 3.14159265358979 / 180;
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()))
                                       .toRotationMatrix();
  const Eigen::Vector3d u_axis = rotation * Eigen::Vector3d(-1, 0, 0);
  const Eigen::Vector3d v_axis = rotation * Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d normal = u_axis.cross(v_axis);
  const Eigen::Vector3d origin(45, y_mm, 24);  // seen at pixel (410, 60)
  SyntheticNWireFrame frame;
  for (const Wire& wire : phantom.wires) {
    const Eigen::Vector3d d = wire.to - wire.from;
    const double t = normal.dot(origin - wire.from) / normal.dot(d);
    const Eigen::Vector3d p = wire.from + t * d - origin;
    frame.truth.emplace_back(p.dot(u_axis) / spacing + 410, p.dot(v_axis) / spacing + 60);
  }
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(1e-9, 1.0);
  cv::Mat pixels(height, width, CV_32F);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      pixels.at<float>(y, x) = static_cast<float>(18 * std::sqrt(-2 * std::log(uniform(random))));
  }
  cv::Mat echoes = cv::Mat::zeros(height, width, CV_32F);
  for (const Eigen::Vector2d& dot : frame.truth) {
    for (int y = static_cast<int>(dot.y()) - 12; y <= static_cast<int>(dot.y()) + 12; ++y) {
      for (int x = static_cast<int>(dot.x()) - 16; x <= static_cast<int>(dot.x()) + 16; ++x) {
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        const double du = (x - dot.x()) / 4.0, dv = (y - dot.y()) / 2.5;
        echoes.at<float>(y, x) += static_cast<float>(190 * std::exp(-0.5 * (du * du + dv * dv)));
      }
    }
  }
  // A wall: a long bright band the bar top-hats must remove.
  for (int y = 560; y < 566; ++y) {
    for (int x = 60; x < 760; ++x) echoes.at<float>(y, x) += 150;
  }
  // Clutter: small bright specks, smaller than the opening disc.
  std::uniform_int_distribution<int> column(40, width - 40), row(40, height - 40);
  for (int i = 0; i < 300; ++i) echoes.at<float>(row(random), column(random)) += 120;
  pixels += echoes;
  cv::Mat bytes;
  pixels.convertTo(bytes, CV_8U);
  frame.image = GrayImage(width, height);
  bytes.copyTo(frame.image.AsMat());
  return frame;
}

PlusSegmentationParameters FCalParameters() {
  PlusSegmentationParameters p;  // PLUS's defaults are the fCal 2.0 values
  p.clip_rectangle_origin = Eigen::Vector2i(27, 27);
  p.clip_rectangle_size = Eigen::Vector2i(766, 562);
  return p;
}

TEST(WireSegmenterTest, LabelsEveryWireOfSyntheticFramesWithinHalfAPixel) {
  const PhantomDefinition phantom = FCalPhantom();
  const WireSegmenter segmenter(phantom, FCalParameters(), 820, 616);
  WireDotFinderBuffers buffers;
  int frames = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const double y = 6 + 2.4 * static_cast<double>(seed);
    const double tilt = (static_cast<double>(seed % 5) - 2) * 3;
    const double roll = (static_cast<double>(seed % 3) - 1) * 8;
    const SyntheticNWireFrame frame = DrawFrame(phantom, y, tilt, roll, seed);
    const WireSegmentation result = segmenter.Segment(frame.image, &buffers);
    ASSERT_TRUE(result.ok()) << "seed " << seed << ": " << result.BriefReport();
    ASSERT_EQ(result.dots.size(), 9u);
    for (const LabelledWireDot& dot : result.dots) {
      EXPECT_EQ(dot.label, phantom.wires[dot.wire].name);
      EXPECT_LT((dot.position - frame.truth[dot.wire]).norm(), 0.5)
          << "seed " << seed << " wire " << dot.label << " at " << dot.position.transpose()
          << ", truth " << frame.truth[dot.wire].transpose();
    }
    ++frames;
  }
  EXPECT_EQ(frames, 12);
}

TEST(WireSegmenterTest, FramesWithoutThePhantomSayWhy) {
  const WireSegmenter segmenter(FCalPhantom(), FCalParameters(), 820, 616);
  WireDotFinderBuffers buffers;
  EXPECT_EQ(segmenter.Segment(GrayImage(), &buffers).status, "no_image");
  EXPECT_EQ(segmenter.Segment(GrayImage(640, 480), &buffers).status, "no_image");
  GrayImage blank(820, 616);
  EXPECT_EQ(segmenter.Segment(blank, &buffers).status, "too_few_dots");
  // Only the top pattern in view: too few lines for three patterns.
  SyntheticNWireFrame frame = DrawFrame(FCalPhantom(), 20, 0, 0, 3);
  cv::Mat pixels = frame.image.AsMat();
  pixels(cv::Rect(0, 250, 820, 366)).setTo(10);
  const WireSegmentation partial = segmenter.Segment(frame.image, &buffers);
  EXPECT_FALSE(partial.ok());
  EXPECT_TRUE(partial.status == "too_few_dots" || partial.status == "too_few_lines" ||
              partial.status == "no_pattern")
      << partial.status;
}

TEST(WireSegmenterTest, ANonNPhantomOrAClipOutsideTheImageIsRefused) {
  EXPECT_NE(WireSegmentationProblem(BuiltInThreeWirePhantom(), FCalParameters(), 820, 616)
                .find("no N patterns"),
            std::string::npos);
  PlusSegmentationParameters outside = FCalParameters();
  outside.clip_rectangle_origin = Eigen::Vector2i(900, 10);
  EXPECT_NE(WireSegmentationProblem(FCalPhantom(), outside, 820, 616).find("clip rectangle"),
            std::string::npos);
  PlusSegmentationParameters few = FCalParameters();
  few.number_of_maximum_fiducial_point_candidates = 8;
  EXPECT_NE(WireSegmentationProblem(FCalPhantom(), few, 820, 616).find("fewer than the 9 wires"),
            std::string::npos);
  EXPECT_THROW(WireSegmenter(BuiltInThreeWirePhantom(), FCalParameters(), 820, 616),
               std::invalid_argument);
}

TEST(WireSegmenterTest, OnePatternPhantomsAndOtherSpacingsWork) {
  // A single N of a 15 mm pattern seen at 0.12 mm/pixel, clipped to the middle of the image.
  PhantomDefinition single;
  single.name = "single N";
  single.wires = {{"a", {0, 0, 0}, {0, 30, 0}},
                  {"b", {15, 0, 0}, {0, 30, 0}},
                  {"c", {15, 0, 0.0}, {15, 30, 0}}};
  single.wires[1].from = {13, 0, 0};
  single.wires[1].to = {2, 30, 0};
  single.patterns = {{{0, 1, 2}}};
  PlusSegmentationParameters p;
  p.approximate_spacing_mm_per_pixel = 0.12;
  p.clip_rectangle_origin = Eigen::Vector2i(100, 100);
  p.clip_rectangle_size = Eigen::Vector2i(500, 400);
  const WireSegmenter segmenter(single, p, 820, 616);
  // Draw it: the plane at y = 12 mm, u against x.
  GrayImage image(820, 616);
  cv::Mat pixels = image.AsMat();
  cv::randu(pixels, 0, 40);
  const double xs[3] = {0, 13 - 11 * 12 / 30.0, 15};
  std::vector<Eigen::Vector2d> truth;
  for (double x : xs) truth.emplace_back(450 - x / 0.12, 300.4);
  for (const Eigen::Vector2d& dot : truth) {
    cv::ellipse(pixels, cv::Point(static_cast<int>(dot.x()), 300), cv::Size(6, 3), 0, 0, 360,
                cv::Scalar(220), cv::FILLED);
  }
  WireDotFinderBuffers buffers;
  const WireSegmentation result = segmenter.Segment(image, &buffers);
  ASSERT_TRUE(result.ok()) << result.BriefReport();
  ASSERT_EQ(result.dots.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(result.dots[i].label, single.wires[i].name);
    EXPECT_NEAR(result.dots[i].position.x(), truth[i].x(), 1.0);
  }
}

TEST(WireSegmentationJobTest, SameResultsOnAnyNumberOfThreadsAndCancelKeepsAPrefix) {
  const PhantomDefinition phantom = FCalPhantom();
  const WireSegmenter segmenter(phantom, FCalParameters(), 820, 616);
  std::vector<TrackedFrame> frames;
  for (int i = 0; i < 16; ++i) {
    TrackedFrame frame;
    frame.image = DrawFrame(phantom, 10 + i, i % 3 - 1.0, 0, 100 + i).image;
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose(0, 3) = i;
    frame.SetTransform(kTrackerFromProbe, pose);
    frame.SetTransform(kTrackerFromReference, 2 * Eigen::Matrix4d::Identity() - pose);
    frames.push_back(frame);
  }
  auto run = [&](int threads, JobControl* control) {
    size_t next = 0;
    WireSegmentationJobOptions options;
    options.threads = threads;
    WireSegmentationJob job(
        segmenter, options,
        [&](TrackedFrame* frame) {
          if (next >= frames.size()) return false;
          *frame = frames[next++];
          return true;
        },
        static_cast<int64_t>(frames.size()));
    return job.Run(control);
  };
  const WireSegmentationJobReport one = run(1, nullptr);
  const WireSegmentationJobReport four = run(4, nullptr);
  ASSERT_EQ(one.frames.size(), 16u);
  EXPECT_EQ(one.segmented, 16) << one.BriefReport();
  ASSERT_EQ(four.frames.size(), 16u);
  for (size_t i = 0; i < 16; ++i) {
    ASSERT_EQ(one.frames[i].segmentation.dots.size(), four.frames[i].segmentation.dots.size());
    for (size_t d = 0; d < one.frames[i].segmentation.dots.size(); ++d) {
      EXPECT_EQ(one.frames[i].segmentation.dots[d].position,
                four.frames[i].segmentation.dots[d].position);
    }
  }
  Eigen::Matrix4d reference_from_phantom = Eigen::Matrix4d::Identity();
  reference_from_phantom(2, 3) = 5;
  const TrackedPoints points = one.ToTrackedPoints(reference_from_phantom);
  ASSERT_EQ(points.size(), 16u * 9u);
  EXPECT_EQ(points[9].frame, 1);
  EXPECT_EQ(points[9].label, "7:G1_g1");
  EXPECT_EQ(points[9].tracker_from_probe(0, 3), 1);
  ASSERT_TRUE(points[9].tracker_from_phantom);
  EXPECT_EQ(*points[9].tracker_from_phantom,
            frames[1].Pose(kTrackerFromReference).value() * reference_from_phantom);
  EXPECT_FALSE(one.ToTrackedPoints(std::nullopt)[0].tracker_from_phantom);

  JobControl control([&](const JobProgress& progress) {
    if (progress.done >= 5) control.RequestCancel();
  });
  const WireSegmentationJobReport cancelled = run(2, &control);
  EXPECT_TRUE(cancelled.cancelled);
  // Progress counts frames done in any order; the report keeps the unbroken prefix, so of the
  // 5 done on 2 threads one may lie beyond a frame still running (it failed once in CI with 4).
  EXPECT_GE(cancelled.frames.size(), 4u);
  EXPECT_LT(cancelled.frames.size(), 16u);
}

}  // namespace
}  // namespace uscal
