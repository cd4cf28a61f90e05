// The recorded poses carry exactly the noise, latency, outliers and dropouts that were asked
// for (statistics over thousands of frames).
#include "core/simulation/tracker_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation/simulator.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

struct RmsError {
  double position_mm = 0;
  double rotation_deg = 0;
  int count = 0;
};

RmsError RmsOf(const std::vector<Eigen::Matrix4d>& truth, const TrackedSequence& sequence,
               const TransformName& name) {
  RmsError rms;
  double p2 = 0, r2 = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto pose = sequence.frames[i].Pose(name);
    if (!pose) continue;
    const PoseError e = PoseErrorOf(truth[i], *pose);
    p2 += e.position_mm * e.position_mm;
    r2 += e.rotation_deg * e.rotation_deg;
    ++rms.count;
  }
  rms.position_mm = std::sqrt(p2 / rms.count);
  rms.rotation_deg = std::sqrt(r2 / rms.count);
  return rms;
}

SimulationOptions PosesOnly(Phantom phantom, int frames, uint64_t seed) {
  SimulationOptions o;
  o.phantom = phantom;
  o.frames = frames;
  o.seed = seed;
  o.render_images = false;
  return o;
}

TEST(TrackerNoise, RmsMatchesTheSettingsForEverySensor) {
  for (uint64_t seed : {1u, 7u, 42u}) {
    for (const auto& [position, rotation] : {std::pair{0.8, 0.15}, std::pair{2.5, 0.5}}) {
      SimulationOptions o = PosesOnly(Phantom::kCambridge, 5000, seed);
      o.noise_position_mm = position;
      o.noise_rotation_deg = rotation;
      o.moving_phantom = true;
      const SimulatedScan scan = Simulate(o);
      const RmsError probe =
          RmsOf(scan.truth.true_tracker_from_probe, scan.sequence, kTrackerFromProbe);
      EXPECT_EQ(probe.count, 5000);
      EXPECT_NEAR(probe.position_mm, position, 0.03 * position) << "seed " << seed;
      EXPECT_NEAR(probe.rotation_deg, rotation, 0.03 * rotation) << "seed " << seed;
      const RmsError phantom =
          RmsOf(scan.truth.true_tracker_from_phantom, scan.sequence, kTrackerFromPhantom);
      EXPECT_NEAR(phantom.position_mm, position, 0.03 * position);
      EXPECT_NEAR(phantom.rotation_deg, rotation, 0.03 * rotation);
    }
    const SimulatedScan pointer = Simulate(PosesOnly(Phantom::kPointer, 5000, seed));
    const RmsError stylus =
        RmsOf(pointer.truth.true_tracker_from_stylus, pointer.sequence, kTrackerFromStylus);
    EXPECT_NEAR(stylus.position_mm, 0.8, 0.03 * 0.8);
    EXPECT_NEAR(stylus.rotation_deg, 0.15, 0.03 * 0.15);
  }
}

TEST(TrackerNoise, NoiseIsUnbiasedAndIsotropic) {
  SimulationOptions o = PosesOnly(Phantom::kSingleWall, 6000, 3);
  o.noise_position_mm = 1.0;
  const SimulatedScan scan = Simulate(o);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < 6000; ++i) {
    const Eigen::Vector3d d = (*scan.sequence.frames[i].Pose(kTrackerFromProbe)).topRightCorner<3, 1>() -
                              scan.truth.true_tracker_from_probe[i].topRightCorner<3, 1>();
    sum += d;
    sum2 += d.cwiseProduct(d);
  }
  const double per_axis = 1.0 / std::sqrt(3.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / 6000, 0, 4 * per_axis / std::sqrt(6000.0));
    EXPECT_NEAR(std::sqrt(sum2[a] / 6000), per_axis, 0.04 * per_axis);
  }
}

TEST(TrackerNoise, ZeroNoiseRecordsTheTruePoses) {
  for (Phantom phantom : {Phantom::kCrossWire, Phantom::kPointer}) {
    SimulationOptions o = PosesOnly(phantom, 200, 5);
    o.noise_position_mm = 0;
    o.noise_rotation_deg = 0;
    const SimulatedScan scan = Simulate(o);
    for (int i = 0; i < 200; ++i) {
      EXPECT_MATRIX_NEAR(*scan.sequence.frames[i].Pose(kTrackerFromProbe),
                         scan.truth.true_tracker_from_probe[i], 1e-12);
    }
  }
}

TEST(TrackerNoise, LatencyRecordsTheEarlierPose) {
  SimulationOptions o = PosesOnly(Phantom::kCambridge, 300, 9);
  o.noise_position_mm = 0;
  o.noise_rotation_deg = 0;
  o.latency_s = 3 / o.frame_rate_hz;  // three frames
  const SimulatedScan scan = Simulate(o);
  for (int i = 3; i < 300; ++i) {
    EXPECT_NEAR(scan.sequence.frames[i].timestamp, i / o.frame_rate_hz, 1e-12);
    EXPECT_MATRIX_NEAR(*scan.sequence.frames[i].Pose(kTrackerFromProbe),
                       scan.truth.true_tracker_from_probe[i - 3], 1e-9);
  }
  // And the probe really moves between frames (the latency matters).
  EXPECT_GT(PoseErrorOf(scan.truth.true_tracker_from_probe[100],
                        scan.truth.true_tracker_from_probe[103]).position_mm, 1.0);
}

TEST(TrackerNoise, OutliersAndDropoutsHitTheRequestedFrames) {
  for (Phantom phantom : {Phantom::kSingleWall, Phantom::kPivot}) {
    SimulationOptions o = PosesOnly(phantom, 500, 11);
    o.outlier_fraction = 0.1;
    o.dropout_fraction = 0.2;
    const SimulatedScan scan = Simulate(o);
    const SimulationTruth& truth = scan.truth;
    ASSERT_EQ(truth.outlier_frames.size(), 50u);
    ASSERT_EQ(truth.dropout_frames.size(), 100u);
    const bool pivot = phantom == Phantom::kPivot;
    const TransformName& name = pivot ? kTrackerFromStylus : kTrackerFromProbe;
    const std::vector<Eigen::Matrix4d>& true_poses =
        pivot ? truth.true_tracker_from_stylus : truth.true_tracker_from_probe;
    int invalid = 0;
    for (int i = 0; i < 500; ++i) {
      const FrameTransform* t = scan.sequence.frames[i].FindTransform(name);
      ASSERT_NE(t, nullptr);
      const bool dropped =
          std::binary_search(truth.dropout_frames.begin(), truth.dropout_frames.end(), i);
      EXPECT_EQ(t->ok(), !dropped) << "frame " << i;
      if (!t->ok()) {
        ++invalid;
        continue;
      }
      const bool outlier =
          std::binary_search(truth.outlier_frames.begin(), truth.outlier_frames.end(), i);
      const double error = PoseErrorOf(true_poses[i], t->matrix).position_mm;
      if (outlier) {
        EXPECT_GT(error, 7.0) << "frame " << i;
      } else {
        EXPECT_LT(error, 4.0) << "frame " << i;
      }
    }
    EXPECT_EQ(invalid, 100);
  }
}

}  // namespace
}  // namespace uscal
