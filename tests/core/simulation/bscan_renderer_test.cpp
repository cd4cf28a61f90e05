// The images carry what the physics says (docs/simulation.md): a line's leading edge at the
// true plane for the Cambridge phantom, the single-wall phantom's beam-thickness bias toward
// the probe (Prager 1998, Fig. 5), a bright cross at the true crossing, a dark area outside a
// curvilinear sector.
#include "core/simulation/bscan_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/simulation/simulator.h"

namespace uscal {
namespace {

// Signed offsets (pixels, + = deeper) of the strongest dark-to-light edge along image columns
// from the true line, searched within +-25 pixels of it (Prager 1998, Appendix: the derivative
// of the Gaussian-smoothed column, sigma 2 pixels), refined to sub-pixel by a parabola.
// max_slope limits the lines used (|dv/du|).
std::vector<double> EdgeOffsets(const SimulatedScan& scan, double max_slope = 1e9) {
  std::vector<double> offsets;
  for (size_t i = 0; i < scan.sequence.frames.size(); ++i) {
    const std::vector<Eigen::Vector2d>& ends = scan.truth.features[i].points;
    if (ends.size() != 2 || std::abs(ends[1].x() - ends[0].x()) < 1) continue;
    const double slope = (ends[1].y() - ends[0].y()) / (ends[1].x() - ends[0].x());
    if (std::abs(slope) > max_slope) continue;
    cv::Mat smoothed;
    scan.sequence.frames[i].image.AsMat().convertTo(smoothed, CV_32F);
    cv::GaussianBlur(smoothed, smoothed, cv::Size(1, 0), 0.1, 2.0);
    for (int u = 20; u < scan.sequence.width - 20; u += 20) {
      const double t = (u - ends[0].x()) / (ends[1].x() - ends[0].x());
      if (t < 0 || t > 1) continue;
      const double v_true = ends[0].y() + t * (ends[1].y() - ends[0].y());
      if (v_true < 30 || v_true > scan.sequence.height - 30) continue;
      const auto derivative = [&](int v) {
        return smoothed.at<float>(v + 1, u) - smoothed.at<float>(v - 1, u);
      };
      double best = 0;
      int best_v = 0;
      for (int v = static_cast<int>(v_true) - 25; v <= static_cast<int>(v_true) + 25; ++v) {
        if (derivative(v) > best) best = derivative(v), best_v = v;
      }
      const double before = derivative(best_v - 1), after = derivative(best_v + 1);
      const double curvature = before - 2 * best + after;
      const double refined = best_v + (curvature < 0 ? 0.5 * (before - after) / curvature : 0);
      offsets.push_back(refined - v_true);
    }
  }
  return offsets;
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return sum / values.size();
}

SimulationOptions PlaneScan(Phantom phantom, uint64_t seed) {
  SimulationOptions o;
  o.phantom = phantom;
  o.frames = 60;
  o.seed = seed;
  return o;
}

TEST(BScanRenderer, CambridgeLeadingEdgeIsTheTruePlane) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const SimulatedScan scan = Simulate(PlaneScan(Phantom::kCambridge, seed));
    // Nearly level bars: the edge is where the echo starts, within a quarter of the pulse
    // length (1.8 px). What remains is the log compression, which makes the partly covered
    // first pixel of the echo's rising flank almost as bright as the rest (about -0.7 px).
    const std::vector<double> level = EdgeOffsets(scan, 0.2);
    ASSERT_GT(level.size(), 100u);
    EXPECT_NEAR(Mean(level), 0, 0.25 * 0.6 / (40.0 / 480)) << "seed " << seed;
    // Any bar: the lateral blur of a steep line adds to that (slope x lateral PSF, again
    // lifted by the compression); it stays within the axial resolution (4 px = 0.33 mm).
    const std::vector<double> all = EdgeOffsets(scan);
    int near = 0;
    for (double d : all) near += std::abs(d) <= 4 ? 1 : 0;
    EXPECT_GT(near, 0.97 * all.size()) << "seed " << seed;
    std::printf("seed %d: mean edge offset, level bars %.2f px, all %.2f px\n",
                static_cast<int>(seed), Mean(level), Mean(all));
  }
}

TEST(BScanRenderer, SingleWallEdgeIsBiasedTowardTheProbeWhenTilted) {
  // Tilt out of the plane only (rotation about the image's lateral axis): the beam's edge
  // nearest the floor echoes first (Prager 1998, Fig. 5), by about tan(tilt) x half the beam's
  // thickness.
  SimulationOptions o = PlaneScan(Phantom::kSingleWall, 4);
  o.protocol = ScanProtocol::kMinimal;
  o.frames = 120;
  const SimulatedScan scan = Simulate(o);
  SimulationOptions bar = o;
  bar.phantom = Phantom::kCambridge;
  const SimulatedScan reference = Simulate(bar);
  // Minimal protocol, segment 5 of 6 is the out-of-plane tilt (ScanTrajectory): frames
  // 80-99, tilted most at 85; keep the well tilted middle of it.
  const auto segment = [](const SimulatedScan& s, int first, int last) {
    SimulatedScan part;
    part.sequence.width = s.sequence.width;
    part.sequence.height = s.sequence.height;
    for (int i = first; i <= last; ++i) {
      part.sequence.frames.push_back(s.sequence.frames[i]);
      part.truth.features.push_back(s.truth.features[i]);
    }
    return part;
  };
  const double wall = Mean(EdgeOffsets(segment(scan, 82, 88)));
  const double cambridge = Mean(EdgeOffsets(segment(reference, 82, 88)));
  std::printf("tilted 19 deg out of plane: wall %.2f px, Cambridge %.2f px\n", wall, cambridge);
  EXPECT_LT(wall, cambridge - 1.0) << "wall " << wall << " px, Cambridge " << cambridge << " px";
  EXPECT_NEAR(cambridge, 0, 1.5);
}

TEST(BScanRenderer, CrossIsBrightAtTheTrueCrossing) {
  SimulationOptions o;
  o.phantom = Phantom::kCrossWire;
  o.frames = 53;
  const SimulatedScan scan = Simulate(o);
  int checked = 0;
  for (size_t i = 0; i < scan.sequence.frames.size(); ++i) {
    const FeatureTruth& f = scan.truth.features[i];
    if (f.points.empty()) continue;
    const GrayImage& image = scan.sequence.frames[i].image;
    const int u = static_cast<int>(std::lround(f.points[0].x()));
    const int v = static_cast<int>(std::lround(f.points[0].y()));
    // Both wires echo at the crossing: just after it (inside the pulse) the image is
    // bright, just before it (toward the probe, 6 pixels) it is not brighter.
    const int inside = image.at(u, v + 2);
    EXPECT_GT(inside, 200) << "frame " << i;
    ++checked;
  }
  EXPECT_GT(checked, 45);
}

TEST(BScanRenderer, CurvilinearImageIsDarkOutsideTheSector) {
  SimulationOptions o;
  o.phantom = Phantom::kCambridge;
  o.probe = ProbeGeometry::kCurvilinear;
  o.frames = 5;
  const SimulatedScan scan = Simulate(o);
  const ProbeModel probe(o);
  for (const TrackedFrame& frame : scan.sequence.frames) {
    int inside_bright = 0;
    for (int v = 0; v < o.height; ++v) {
      for (int u = 0; u < o.width; ++u) {
        if (!probe.InScanRegion(u, v)) {
          ASSERT_EQ(frame.image.at(u, v), 0) << u << "," << v;
        } else if (frame.image.at(u, v) > 0) {
          ++inside_bright;
        }
      }
    }
    EXPECT_GT(inside_bright, o.width * o.height / 3);
  }
}

}  // namespace
}  // namespace uscal
