// The point-target proposals on a real recording: PLUS's freehand N-wire sequence
// (../shared/data), two layers of three wires, so six dots per frame. The file has no
// ground truth (no fiducial annotations), so the test asks for what must hold of it: a
// confident proposal on most frames, and the three dots of each N collinear in the image
// (the plane of an N's three wires cuts the B-scan in a straight line).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "core/io/sequence_metafile.h"
#include "core/segmentation/point_target_detector.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Distance of the middle point (in u) of three from the line through the outer two.
double MiddleOffLine(std::vector<Eigen::Vector2d> dots) {
  std::sort(dots.begin(), dots.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  const Eigen::Vector2d d = (dots[2] - dots[0]).normalized();
  const Eigen::Vector2d r = dots[1] - dots[0];
  return std::abs(d.x() * r.y() - d.y() * r.x());
}

TEST(PointTargetRecordingTest, NWireDotsAreProposedAndCollinearPerLayer) {
  USCAL_REQUIRE_SHARED_DATA(path, "NwirePhantomFreehand.igs.mha");
  SequenceMetafileReader reader(path);
  ASSERT_EQ(reader.info().frames, 97);
  const PointTargetDetector detector{PointTargetDetectorOptions{}};
  const RegionOfInterest roi = RegionOfInterest::Rectangle(10, 10, 800, 596);
  TrackedFrame frame;
  int frames = 0, with_proposal = 0, with_six = 0, collinear_layers = 0;
  std::vector<double> off_line;
  while (reader.ReadNextFrame(&frame)) {
    ++frames;
    std::vector<Eigen::Vector2d> dots;
    for (const PointTargetCandidate& c : detector.Detect(frame.image, roi)) {
      if (c.confidence >= 0.5) dots.emplace_back(c.u, c.v);
    }
    with_proposal += dots.empty() ? 0 : 1;
    if (dots.size() != 6) continue;
    ++with_six;
    // The two layers: the three upper and the three lower dots.
    std::sort(dots.begin(), dots.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
    for (int layer = 0; layer < 2; ++layer) {
      const double d = MiddleOffLine({dots.begin() + 3 * layer, dots.begin() + 3 * layer + 3});
      off_line.push_back(d);
      collinear_layers += d <= 3.0 ? 1 : 0;
    }
  }
  std::sort(off_line.begin(), off_line.end());
  std::cout << "n-wire recording: frames " << frames << ", with a confident proposal " << with_proposal
            << ", with exactly six " << with_six << ", layers with the middle dot within 3 px of the"
            << " outer dots' line " << collinear_layers << " of " << off_line.size() << ", median off-line "
            << (off_line.empty() ? 0.0 : off_line[off_line.size() / 2]) << " px\n";
  // Measured: 97 of 97 with a proposal, 63 with exactly six, 118 of 126 layers collinear
  // within 3 px (median 1.4 px).
  EXPECT_EQ(frames, 97);
  EXPECT_GE(with_proposal, 95);
  EXPECT_GE(with_six, 55);
  EXPECT_GE(collinear_layers, 0.88 * off_line.size());
}

}  // namespace
}  // namespace uscal
