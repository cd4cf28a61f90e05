// Same options, same bytes: poses, pixels, the truth file and the sequence file.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/sequence_metafile.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

SimulationOptions SmallScan(Phantom phantom, uint64_t seed) {
  SimulationOptions o;
  o.phantom = phantom;
  o.frames = 12;
  o.seed = seed;
  o.outlier_fraction = 0.1;
  o.dropout_fraction = 0.1;
  o.latency_s = 0.02;
  return o;
}

bool SamePixels(const TrackedSequence& a, const TrackedSequence& b) {
  if (a.frames.size() != b.frames.size() || a.width != b.width || a.height != b.height) {
    return false;
  }
  for (size_t i = 0; i < a.frames.size(); ++i) {
    if (std::memcmp(a.frames[i].image.data(), b.frames[i].image.data(),
                    a.frames[i].image.size_bytes()) != 0) {
      return false;
    }
  }
  return true;
}

TEST(SimulatorDeterminism, SameSeedSamePixelsAndPoses) {
  for (Phantom phantom : {Phantom::kCrossWire, Phantom::kSingleWall,
                                   Phantom::kPointer}) {
    const SimulatedScan a = Simulate(SmallScan(phantom, 4));
    const SimulatedScan b = Simulate(SmallScan(phantom, 4));
    const SimulatedScan c = Simulate(SmallScan(phantom, 5));
    ASSERT_TRUE(a.sequence.has_images());
    EXPECT_TRUE(SamePixels(a.sequence, b.sequence)) << PhantomName(phantom);
    EXPECT_FALSE(SamePixels(a.sequence, c.sequence)) << PhantomName(phantom);
    for (size_t i = 0; i < a.sequence.frames.size(); ++i) {
      const FrameTransform* ta = a.sequence.frames[i].FindTransform(kTrackerFromProbe);
      const FrameTransform* tb = b.sequence.frames[i].FindTransform(kTrackerFromProbe);
      ASSERT_NE(ta, nullptr);
      ASSERT_NE(tb, nullptr);
      EXPECT_EQ(ta->matrix, tb->matrix);
      EXPECT_EQ(ta->status, tb->status);
    }
  }
}

TEST(SimulatorDeterminism, SameOptionsSameFiles) {
  const std::string dir = testing::TempDir("SimulatorDeterminism_SameOptionsSameFiles");
  std::vector<std::string> sequences, truths;
  for (int run = 0; run < 2; ++run) {
    const SimulatedScan scan = Simulate(SmallScan(Phantom::kCambridge, 8));
    const std::string path = dir + "/run" + std::to_string(run) + ".igs.mha";
    WriteSequenceMetafile(scan.sequence, path);
    WriteSimulationTruth(scan.truth, TruthPathForSequence(path));
    sequences.push_back(ReadWholeFile(path));
    truths.push_back(ReadWholeFile(TruthPathForSequence(path)));
  }
  EXPECT_GT(sequences[0].size(), 12u * 640 * 480 / 20);
  EXPECT_TRUE(sequences[0] == sequences[1]);
  EXPECT_TRUE(truths[0] == truths[1]);
}

TEST(SimulatorDeterminism, NoiseSettingsDoNotChangeTheTrueMotionOrThePixels) {
  SimulationOptions quiet = SmallScan(Phantom::kThreeWire, 3);
  quiet.noise_position_mm = 0;
  quiet.outlier_fraction = 0;
  SimulationOptions noisy = quiet;
  noisy.noise_position_mm = 3;
  noisy.noise_rotation_deg = 1;
  noisy.outlier_fraction = 0.5;
  const SimulatedScan a = Simulate(quiet), b = Simulate(noisy);
  ASSERT_EQ(a.truth.true_tracker_from_probe.size(), b.truth.true_tracker_from_probe.size());
  for (size_t i = 0; i < a.truth.true_tracker_from_probe.size(); ++i) {
    EXPECT_EQ(a.truth.true_tracker_from_probe[i], b.truth.true_tracker_from_probe[i]);
  }
  EXPECT_TRUE(SamePixels(a.sequence, b.sequence));
}

TEST(SimulatorDeterminism, CancelledJobReturnsAnEmptyScan) {
  JobControl control;
  control.RequestCancel();
  const SimulatedScan scan = Simulate(SmallScan(Phantom::kCambridge, 1), &control);
  EXPECT_TRUE(scan.sequence.frames.empty());
}

TEST(SimulatorDeterminism, InvalidOptionsThrowInputError) {
  SimulationOptions o;
  o.noise_position_mm = -1;
  EXPECT_THROW(Simulate(o), InputError);
}

}  // namespace
}  // namespace uscal
