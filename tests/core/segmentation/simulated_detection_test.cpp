// The line and point-target detectors on simulated scans, scored against the simulator's
// ground truth (issue "line detection", Must show): Cambridge and single-wall lines within a
// pixel at both ends, frames with no visible line rejected, the m < n acceptance test on a
// sector ROI, the beam-thickness bias against the angle of incidence (Prager 1998, Fig. 5), and
// the hit rate and pixel error of the point-target proposals. The measured figures are in
// docs/line-detection.md; this test prints them (run it with --gtest_filter and read stdout).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "core/io/phantom_json.h"
#include "core/segmentation/line_detection_scoring.h"
#include "core/segmentation/line_detector.h"
#include "core/segmentation/point_target_scoring.h"
#include "core/simulation/probe_model.h"
#include "core/simulation/rigid_transform.h"
#include "core/simulation/simulator.h"

namespace uscal {
namespace {

constexpr double kDegrees = 180 / 3.14159265358979323846;

SimulatedScan SimulatePlane(Phantom phantom, uint64_t seed, int frames,
                            ProbeGeometry probe = ProbeGeometry::kLinear) {
  SimulationOptions options;  // default noise, 640 x 480 at 40 mm
  options.phantom = phantom;
  options.seed = seed;
  options.frames = frames;
  options.probe = probe;
  return Simulate(options);
}

// The ROI the GUI proposes for the simulator's 640 x 480 images: the central 80 %.
RegionOfInterest DefaultRoi() { return RegionOfInterest::Rectangle(64, 48, 512, 384); }

LineDetectorOptions DetectorOptions(const RegionOfInterest& roi) {
  LineDetectorOptions options;
  options.roi = roi;
  return options;
}

// The floor's unit normal in plane coordinates (u mm, v mm, elevation) at frame f.
Eigen::Vector3d PlaneNormal(const SimulationTruth& truth, int f) {
  const Eigen::Matrix4d plane_from_phantom = RigidInverse(ProbeModel(truth.options).ProbeFromPlane()) *
                                             RigidInverse(truth.true_tracker_from_probe[f]) *
                                             truth.true_tracker_from_phantom[f];
  return plane_from_phantom.block<3, 1>(0, 2);
}

// The elevational part of the angle of incidence: how far the floor's normal leans out of
// the B-scan plane, seen along the beam (linear probe, beam along +v). Prager 1998, Fig. 5:
// only this tilt spreads the slices of the beam's thickness over different depths.
double ElevationalIncidenceDeg(const SimulationTruth& truth, int f) {
  const Eigen::Vector3d n = PlaneNormal(truth, f);
  return std::atan2(std::abs(n.z()), std::abs(n.y())) * kDegrees;
}

struct PlaneScanScore {
  int frames = 0, accepted = 0, within_one_pixel = 0;
  std::vector<double> offsets_px;      // mean of the two ends' signed offsets, per accepted frame
  std::vector<double> worst_px;        // the larger |offset| of the two ends, per accepted frame
  std::vector<double> angles_deg;      // elevational incidence, per accepted frame
  std::vector<double> in_plane_deg;    // |in-plane tilt| of the true line, per accepted frame
  int too_steep = 0;                   // frames rejected as too steep
  double least_steep_rejected_deg = 90;  // the smallest true in-plane tilt of those
  int rejected_otherwise = 0;
  double Fraction() const { return accepted > 0 ? static_cast<double>(within_one_pixel) / accepted : 0; }
  // Accepted frames whose true line is tilted in the plane by less than max_deg, and how
  // many of them are within a pixel at both ends.
  std::pair<int, int> WithinOnePixelUpTo(double max_deg) const {
    int count = 0, within = 0;
    for (size_t i = 0; i < worst_px.size(); ++i) {
      if (in_plane_deg[i] >= max_deg) continue;
      ++count;
      within += worst_px[i] <= 1.0 ? 1 : 0;
    }
    return {count, within};
  }
};

void ScorePlaneScan(const SimulatedScan& scan, const LineDetector& detector, PlaneScanScore* score) {
  for (const TrackedFrame& frame : scan.sequence.frames) {
    const int f = static_cast<int>(&frame - scan.sequence.frames.data());
    const std::vector<Eigen::Vector2d>& truth = scan.truth.features[f].points;
    ASSERT_EQ(truth.size(), 2u) << "frame " << f << ": a plane phantom's line is always in the image";
    ++score->frames;
    const Eigen::Vector2d d = truth[1] - truth[0];
    const double in_plane_deg = std::atan2(std::abs(d.y()), std::abs(d.x())) * kDegrees;
    const LineDetection detection = detector.Detect(frame.image);
    const auto offsets = ScoreLineEnds(detection, truth[0], truth[1]);
    if (!offsets) {
      if (detection.reason == kReasonTooSteep) {
        ++score->too_steep;
        score->least_steep_rejected_deg = std::min(score->least_steep_rejected_deg, in_plane_deg);
      } else {
        ++score->rejected_otherwise;
      }
      continue;
    }
    ++score->accepted;
    score->within_one_pixel += offsets->MaxAbs() <= 1.0 ? 1 : 0;
    score->offsets_px.push_back(0.5 * (offsets->end1_px + offsets->end2_px));
    score->worst_px.push_back(offsets->MaxAbs());
    score->angles_deg.push_back(ElevationalIncidenceDeg(scan.truth, f));
    score->in_plane_deg.push_back(in_plane_deg);
  }
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

PlaneScanScore ScoreCambridgeScans(double max_tilt_deg) {
  LineDetectorOptions options = DetectorOptions(DefaultRoi());
  options.max_tilt_deg = max_tilt_deg;
  const LineDetector detector(options, 640, 480);
  PlaneScanScore score;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    ScorePlaneScan(SimulatePlane(Phantom::kCambridge, seed, 60), detector, &score);
  }
  return score;
}

// With lines steeper than 30 degrees rejected (LineDetectorOptions::max_tilt_deg, not the
// default: see the bias test below and docs/line-detection.md for why).
TEST(SimulatedDetectionTest, CambridgeLinesWithinOnePixelAtBothEnds) {
  const PlaneScanScore score = ScoreCambridgeScans(30);
  std::cout << "cambridge, max tilt 30 deg: frames " << score.frames << ", accepted "
            << score.accepted << ", within 1 px at both ends " << score.within_one_pixel << " ("
            << 100 * score.Fraction() << " %), mean signed offset " << Mean(score.offsets_px)
            << " px; rejected as too steep " << score.too_steep << " (true tilt >= "
            << score.least_steep_rejected_deg << " deg), otherwise " << score.rejected_otherwise << "\n";
  EXPECT_GE(score.within_one_pixel, 0.98 * score.accepted);
  // Every frame shows the bar: the only rejections are lines steeper than the limit (the
  // fitted tilt may differ from the true one by a fraction of a degree).
  EXPECT_EQ(score.rejected_otherwise, 0);
  EXPECT_GE(score.least_steep_rejected_deg, 29.0);
  EXPECT_GE(score.accepted, 0.4 * score.frames);
}

// With every line kept (the default, as the paper), the offset grows toward the probe with
// the line's tilt in the image: the lateral beam width (sigma 0.18 mm, 2.16 px) blurs a line
// tilted by a along the scan line by sigma tan(a), and log compression moves the steepest
// rise up by a fraction of that blur (LineDetectorOptions::max_tilt_deg, docs/line-detection.md).
TEST(SimulatedDetectionTest, CambridgeBiasGrowsWithTiltInTheImage) {
  const PlaneScanScore score = ScoreCambridgeScans(LineDetectorOptions().max_tilt_deg);
  const auto [level, level_within] = score.WithinOnePixelUpTo(10.0);
  const auto [up_to_30, up_to_30_within] = score.WithinOnePixelUpTo(30.0);
  const std::vector<AngleBin> bins = BinOffsetsByAngle(score.in_plane_deg, score.offsets_px, 10.0);
  std::cout << "cambridge, default options: frames " << score.frames << ", accepted "
            << score.accepted << ", within 1 px at both ends " << score.within_one_pixel << " ("
            << 100 * score.Fraction() << " %); tilted < 10 deg: " << level_within << " of " << level
            << " within 1 px; < 30 deg: " << up_to_30_within << " of " << up_to_30 << "\n"
            << "by in-plane tilt of the true line:\n" << AngleBinTable(bins, 40.0 / 480);
  EXPECT_EQ(score.accepted, score.frames);
  ASSERT_GE(up_to_30, 60);
  EXPECT_GE(up_to_30_within, 0.98 * up_to_30);
  // The model: offset(a) - offset(0) = -k sigma_lateral tan(a), k of order one. Fitted by
  // least squares over the frames, k must come out between 0.5 and 1.2.
  constexpr double kLateralSigmaPx = 0.18 / (40.0 / 480);
  const double level_offset = bins.front().mean_offset_px;
  double tt = 0, to = 0;
  for (size_t i = 0; i < score.offsets_px.size(); ++i) {
    const double t = kLateralSigmaPx * std::tan(score.in_plane_deg[i] / kDegrees);
    tt += t * t;
    to += t * (level_offset - score.offsets_px[i]);
  }
  const double k = to / tt;
  std::cout << "offset(0) - offset(tilt) = k sigma_lateral tan(tilt) with k = " << k << "\n";
  EXPECT_GT(k, 0.5);
  EXPECT_LT(k, 1.2);
  EXPECT_LT(bins.back().mean_offset_px, level_offset - 1.0);
}

TEST(SimulatedDetectionTest, FramesWithNoVisibleLineAreRejected) {
  // An ROI over the water above the bar only (its lowest pixel 15 rows above the true line
  // wherever the ROI is): speckle, no line. Each frame gets its own ROI, so its own detector.
  const SimulatedScan scan = SimulatePlane(Phantom::kCambridge, 7, 60);
  int tested = 0, accepted = 0;
  for (size_t f = 0; f < scan.sequence.frames.size(); ++f) {
    const std::vector<Eigen::Vector2d>& truth = scan.truth.features[f].points;
    ASSERT_EQ(truth.size(), 2u);
    const auto true_v = [&](double u) {
      return truth[0].y() + (u - truth[0].x()) * (truth[1].y() - truth[0].y()) / (truth[1].x() - truth[0].x());
    };
    const int bottom = static_cast<int>(std::floor(std::min(true_v(64), true_v(575)))) - 15;
    if (bottom - 4 < 40) continue;  // too little water above the bar for a useful ROI
    const LineDetector detector(DetectorOptions(RegionOfInterest::Rectangle(64, 4, 512, bottom - 4)), 640, 480);
    const LineDetection detection = detector.Detect(scan.sequence.frames[f].image);
    ++tested;
    accepted += detection.accepted ? 1 : 0;
    EXPECT_FALSE(detection.accepted) << "frame " << f << ": " << detection.BriefReport();
  }
  std::cout << "no visible line: " << accepted << " of " << tested << " frames accepted\n";
  EXPECT_GE(tested, 30);
}

TEST(SimulatedDetectionTest, SectorRoiUsesTheScanLinesTheLineCrosses) {
  // A curvilinear probe's sector (Prager 1998, Fig. 14): a line near the top of the sector
  // crosses only the middle scan lines' spans, so m < n, and a line that would fail
  // consensus >= p n is rightly accepted with consensus >= p m.
  SimulationOptions sim;
  sim.phantom = Phantom::kCambridge;
  sim.probe = ProbeGeometry::kCurvilinear;
  sim.frames = 60;
  sim.seed = 3;
  const ProbeModel probe(sim);
  const Eigen::Vector2d apex = probe.apex() / probe.sx();
  // The face's arc bulges above the image's top row at the fan's sides (the apex is above
  // the image), so the inner arc starts where its ends are 8 rows into the image.
  const double half = probe.half_angle() * kDegrees - 2;
  const double inner = (probe.radius_mm() / probe.sx() + 8) / std::cos(half / kDegrees);
  const double outer = (probe.radius_mm() + probe.depth_mm()) / probe.sx() - 8;
  const RegionOfInterest sector = RegionOfInterest::Sector(apex, inner, outer, -half, half);
  ASSERT_TRUE(sector.FitsInImage(640, 480));
  const LineDetector detector(DetectorOptions(sector), 640, 480);
  const SimulatedScan scan = Simulate(sim);
  const int n = detector.options().num_scan_lines;
  const double p = detector.options().fraction;
  int accepted = 0, within = 0, on_bar = 0, short_lines = 0, saved_by_m = 0;
  for (size_t f = 0; f < scan.sequence.frames.size(); ++f) {
    const LineDetection detection = detector.Detect(scan.sequence.frames[f].image);
    if (!detection.accepted) continue;
    ++accepted;
    const std::vector<Eigen::Vector2d>& truth = scan.truth.features[f].points;
    ASSERT_EQ(truth.size(), 2u);
    const double worst = ScoreLineEnds(detection, truth[0], truth[1])->MaxAbs();
    within += worst <= 1.0 ? 1 : 0;
    on_bar += worst <= 4.0 ? 1 : 0;
    EXPECT_LE(detection.m, n);
    EXPECT_GE(detection.consensus, p * detection.m);
    short_lines += detection.m < n ? 1 : 0;
    saved_by_m += detection.consensus < p * n ? 1 : 0;
  }
  std::cout << "sector: frames " << scan.sequence.frames.size() << ", accepted " << accepted
            << ", within 1 px " << within << ", within 4 px " << on_bar << ", m < n on " << short_lines
            << ", accepted only because m < n " << saved_by_m << "\n";
  EXPECT_GE(accepted, 0.9 * scan.sequence.frames.size());
  // On the bar, not garbage: within the axial resolution (4 px = 0.33 mm) at both ends; the
  // 1 px figure is printed, it falls short for tilted lines as on the linear probe.
  EXPECT_EQ(on_bar, accepted);
  EXPECT_GE(short_lines, 0.5 * accepted);
  EXPECT_GT(saved_by_m, 0);
}

TEST(SimulatedDetectionTest, SingleWallBiasGrowsWithIncidenceTowardTheProbe) {
  const LineDetector detector(DetectorOptions(DefaultRoi()), 640, 480);
  PlaneScanScore score;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    ScorePlaneScan(SimulatePlane(Phantom::kSingleWall, seed, 200), detector, &score);
  }
  // Only lines nearly level in the image (in-plane tilt < 10 degrees), so the table shows
  // the elevational effect of Fig. 5 alone, not the in-plane tilt's (see the Cambridge test).
  std::vector<double> angles, offsets;
  int normal = 0, normal_within = 0;
  for (size_t i = 0; i < score.offsets_px.size(); ++i) {
    if (score.in_plane_deg[i] >= 10.0) continue;
    angles.push_back(score.angles_deg[i]);
    offsets.push_back(score.offsets_px[i]);
    if (score.angles_deg[i] >= 2.0) continue;
    ++normal;
    normal_within += score.worst_px[i] <= 1.0 ? 1 : 0;
  }
  const std::vector<AngleBin> bins = BinOffsetsByAngle(angles, offsets, 2.0);
  std::cout << "single wall: frames " << score.frames << ", accepted " << score.accepted
            << ", within 1 px at both ends " << score.within_one_pixel << "; level lines "
            << angles.size() << ", of them at normal incidence (< 2 deg) " << normal
            << ", within 1 px " << normal_within << "\n"
            << "by elevational incidence, level lines only:\n"
            << AngleBinTable(bins, 40.0 / 480);
  ASSERT_GE(bins.size(), 5u);
  // Near normal incidence the echo starts at the wall: within a pixel, like Cambridge.
  ASSERT_GE(normal, 10);
  EXPECT_GE(normal_within, 0.98 * normal);
  // Farther out the echo starts earlier (negative: toward the probe), more with the angle:
  // every bin with enough frames lies above (nearer zero than) the one two bins further out.
  for (size_t i = 0; i + 2 < bins.size(); ++i) {
    if (bins[i].count < 5 || bins[i + 2].count < 5) continue;
    EXPECT_GT(bins[i].mean_offset_px, bins[i + 2].mean_offset_px) << "bin " << bins[i].from_deg;
  }
  EXPECT_LT(bins.back().mean_offset_px, bins.front().mean_offset_px - 1.0);
  EXPECT_LT(bins.back().mean_offset_px, -1.0);
}

// The point-target proposals of a simulated wire scan against the true target positions.
PointTargetScore ScorePointTargets(const SimulationOptions& base, int seeds) {
  PointTargetDetectorOptions options;
  if (base.phantom == Phantom::kCrossWire) options.shape = PointTargetDetectorOptions::Shape::kCross;
  const PointTargetDetector detector{options};
  const RegionOfInterest roi = RegionOfInterest::Rectangle(8, 8, 624, 464);
  PointTargetScore score;
  for (int seed = 1; seed <= seeds; ++seed) {
    SimulationOptions simulation = base;
    simulation.seed = static_cast<uint64_t>(seed);
    const SimulatedScan scan = Simulate(simulation);
    for (size_t f = 0; f < scan.sequence.frames.size(); ++f) {
      ScorePointTargetFrame(detector.Detect(scan.sequence.frames[f].image, roi),
                            scan.truth.features[f].points, PointTargetScoringOptions{}, &score);
    }
  }
  return score;
}

SimulationOptions WireScan(Phantom phantom, int frames) {
  SimulationOptions options;
  options.phantom = phantom;
  options.frames = frames;
  return options;
}

TEST(SimulatedDetectionTest, PointTargetProposalsOnCrossWireScans) {
  const PointTargetScore score = ScorePointTargets(WireScan(Phantom::kCrossWire, 53), 3);
  std::cout << "cross-wire: " << score.BriefReport() << "\n";
  // Measured (docs/line-detection.md): 94.7 % hits, median 2.2 px, p95 4.7 px. A proposal
  // is a suggestion the user accepts or corrects, so a couple of pixels (0.17 mm) is as good
  // as a click; the thresholds guard that level with a little room for other seeds.
  ASSERT_GE(score.targets, 100);
  EXPECT_GE(score.HitRate(), 0.90);
  EXPECT_LE(score.ErrorQuantile(0.5), 2.5);
  EXPECT_LE(score.ErrorQuantile(0.95), 5.5);
}

TEST(SimulatedDetectionTest, PointTargetProposalsOnThreeWireScans) {
  const PointTargetScore score = ScorePointTargets(WireScan(Phantom::kThreeWire, 60), 3);
  std::cout << "three-wire: " << score.BriefReport() << "\n";
  // Measured (docs/line-detection.md): three-wire 84 % hits, median 2.1 px, p95 5.0 px;
  // N-wire 90 %, 2.2 px, 5.2 px (v is the dot's leading edge, u the middle of its streak).
  // Guards that level with a little room.
  ASSERT_GE(score.targets, 100);
  EXPECT_GE(score.HitRate(), 0.78);
  EXPECT_LE(score.ErrorQuantile(0.5), 2.6);
  EXPECT_LE(score.ErrorQuantile(0.95), 5.5);
}

TEST(SimulatedDetectionTest, PointTargetProposalsOnNWireScans) {
  SimulationOptions options = WireScan(Phantom::kWire, 60);
  options.phantom_definition = ReadPhantomDefinition(std::string(USCAL_SOURCE_DIR) + "/resources/phantoms/n-wire.json");
  const PointTargetScore score = ScorePointTargets(options, 3);
  std::cout << "n-wire: " << score.BriefReport() << "\n";
  // Measured (docs/line-detection.md): three-wire 84 % hits, median 2.1 px, p95 5.0 px;
  // N-wire 90 %, 2.2 px, 5.2 px (v is the dot's leading edge, u the middle of its streak).
  // Guards that level with a little room.
  ASSERT_GE(score.targets, 100);
  EXPECT_GE(score.HitRate(), 0.78);
  EXPECT_LE(score.ErrorQuantile(0.5), 2.6);
  EXPECT_LE(score.ErrorQuantile(0.95), 5.5);
}

}  // namespace
}  // namespace uscal
