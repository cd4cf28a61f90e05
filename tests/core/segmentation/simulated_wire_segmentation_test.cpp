// The wire segmentation on simulated freehand scans of an N-wire phantom (core/simulation),
// scored against the simulator's ground truth over several seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/segmentation/wire_segmenter.h"
#include "core/simulation/simulator.h"

namespace uscal {
namespace {

// The fCal 2.0 phantom with each wire given from its back end to its front end (the same
// wires). The simulator scans with the image's normal along a wire's from -> to direction and
// its u along the phantom's x; PLUS's labelling wants the first wire of each pattern at the
// right of the image, which this direction gives.
PhantomDefinition BackToFrontFCalPhantom() {
  PhantomDefinition phantom;
  phantom.name = "fCal 2.0, wires back to front";
  const double z[3] = {20, 10, 0};
  const double diagonal[3][2] = {{55, 35}, {35, 55}, {55, 40}};
  const double first_x[3] = {30, 30, 35};
  for (int p = 0; p < 3; ++p) {
    const std::string n = std::to_string(p + 1);
    auto wire = [&](const std::string& name, double front_x, double back_x) {
      phantom.wires.push_back(
          {name, Eigen::Vector3d(back_x, 40, z[p]), Eigen::Vector3d(front_x, 0, z[p])});
    };
    wire("p" + n + "_first", first_x[p], first_x[p]);
    wire("p" + n + "_diagonal", diagonal[p][0], diagonal[p][1]);
    wire("p" + n + "_last", 60, 60);
    phantom.patterns.push_back({{3 * p, 3 * p + 1, 3 * p + 2}});
  }
  return phantom;
}

TEST(SimulatedWireSegmentationTest, FindsAndLabelsTheWiresOfSimulatedScans) {
  const PhantomDefinition phantom = BackToFrontFCalPhantom();
  int visible = 0, segmented = 0, dots = 0, correct = 0;
  // Dot centre minus true wire position: the simulated echo trails below the wire (its
  // ring-down), so the intensity centre sits a constant few pixels deeper, as on real scans,
  // where the calibration's translation absorbs it. What must be small is the spread.
  std::vector<Eigen::Vector2d> offsets;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SimulationOptions options;
    options.phantom = Phantom::kWire;
    options.phantom_definition = phantom;
    options.seed = seed;
    options.frames = 150;
    options.width = 820;
    options.height = 616;
    options.depth_mm = 48;
    const SimulatedScan scan = Simulate(options);
    PlusSegmentationParameters parameters;
    parameters.approximate_spacing_mm_per_pixel = options.depth_mm / options.height;
    parameters.clip_rectangle_origin = Eigen::Vector2i(20, 20);
    parameters.clip_rectangle_size = Eigen::Vector2i(780, 576);
    const WireSegmenter segmenter(phantom, parameters, options.width, options.height);
    WireDotFinderBuffers buffers;
    for (size_t f = 0; f < scan.sequence.frames.size(); ++f) {
      const FeatureTruth& truth = scan.truth.features[f];
      // Frames that show every wire well inside the search rectangle.
      bool all_in = truth.points.size() == phantom.wires.size();
      const cv::Rect search = segmenter.setup().search;
      for (const Eigen::Vector2d& p : truth.points) {
        all_in = all_in && p.x() > search.x + 20 && p.y() > search.y + 20 &&
                 p.x() < search.x + search.width - 20 && p.y() < search.y + search.height - 20;
      }
      if (!all_in) continue;
      ++visible;
      const WireSegmentation result = segmenter.Segment(scan.sequence.frames[f].image, &buffers);
      if (!result.ok()) continue;
      ++segmented;
      for (const LabelledWireDot& dot : result.dots) {
        ++dots;
        for (size_t i = 0; i < truth.points.size(); ++i) {
          if (truth.labels[i] == dot.label && (truth.points[i] - dot.position).norm() < 10) {
            ++correct;
            offsets.push_back(dot.position - truth.points[i]);
          }
        }
      }
    }
  }
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& offset : offsets)
    mean += offset / static_cast<double>(offsets.size());
  double spread = 0;
  for (const Eigen::Vector2d& offset : offsets) {
    spread += (offset - mean).squaredNorm() / static_cast<double>(offsets.size());
  }
  spread = std::sqrt(spread);
  std::printf(
      "simulated: %d frames show all 9 wires, %d segmented; %d of %d dots labelled right, "
      "centre - truth %.2f, %.2f px on average, spread %.2f px RMS\n",
      visible, segmented, correct, dots, mean.x(), mean.y(), spread);
  ASSERT_GE(visible, 10);
  EXPECT_GE(segmented, 0.3 * visible);
  EXPECT_EQ(correct, dots);
  EXPECT_LT(spread, 1.0);
}

}  // namespace
}  // namespace uscal
