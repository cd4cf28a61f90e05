// The live calibration of point observations (issue 20, item 1): the cross-wire's suggestions
// become observations only when confirmed (RequestConfirmSuggestion), and N-wire frames give
// their labelled dots (the segmentation of `uscal segment-wires`) solved by the N-wire engine
// of `uscal calibrate --plus-config`; both kept in a points CSV that is readable after every
// frame.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/calibration/n_wire_calibration.h"
#include "core/geometry/frames.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/session/live_calibration_component.h"
#include "core/simulation/simulator.h"
#include "tests/core/session/small_scan.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using S = LiveState;

// A component on the calling thread with what it reported.
struct Recorder {
  std::vector<std::string> errors;
  std::vector<LiveSegmentedFrame> segmented;
  InlineJobRunner runner;
  LiveCalibrationComponent live{&runner, Events()};

  LiveCalibrationEvents Events() {
    LiveCalibrationEvents events;
    events.error = [this](const std::string& message) { errors.push_back(message); };
    events.frame_segmented = [this](const LiveSegmentedFrame& f) { segmented.push_back(f); };
    return events;
  }
};

TEST(LivePointCalibrationTest, CrossWireSuggestionsCountOnlyWhenConfirmed) {
  SimulationOptions simulation = testing::SmallScan(Phantom::kCrossWire, 5);
  simulation.frames = 60;
  const SimulatedScan scan = Simulate(simulation);
  const std::string path = testing::TempDir("live_cross_wire") + "/S.points.csv";
  Recorder recorder;
  LiveCalibrationComponent& live = recorder.live;
  LiveCalibrationOptions options = LiveCalibrationOptions::For(Phantom::kCrossWire);
  options.observations_path = path;
  options.solve_every_frames = 10;
  ASSERT_TRUE(live.RequestSetOptions(options));
  ASSERT_TRUE(live.RequestStart());
  size_t confirmed = 0, without_suggestion = 0;
  for (const TrackedFrame& frame : scan.sequence.frames) {
    ASSERT_TRUE(live.RequestAddFrame(frame));
    const LiveSegmentedFrame& newest = recorder.segmented.back();
    EXPECT_EQ(live.status().frames_with_features, static_cast<long long>(confirmed))
        << "a suggestion is not an observation until confirmed";
    if (newest.suggestions.empty()) {
      ++without_suggestion;
      EXPECT_FALSE(live.RequestConfirmSuggestion());
      EXPECT_NE(recorder.errors.back().find("has no suggestion"), std::string::npos);
      continue;
    }
    // Every other suggestion: the user skips some.
    if (newest.index % 2 == 1) continue;
    ASSERT_TRUE(live.RequestConfirmSuggestion()) << recorder.errors.back();
    ++confirmed;
    EXPECT_FALSE(live.RequestConfirmSuggestion(newest.index)) << "confirmed twice";
    EXPECT_NE(recorder.errors.back().find("confirmed already"), std::string::npos);
    // On disk at once, with the suggestion's position and the frame's pose.
    const TrackedPoints kept = ReadPointsCsv(path);
    ASSERT_EQ(kept.size(), confirmed);
    EXPECT_EQ(kept.back().frame, newest.index);
    EXPECT_NEAR(kept.back().u, newest.suggestions.front().u, 1e-6);
    EXPECT_NEAR(kept.back().v, newest.suggestions.front().v, 1e-6);
    EXPECT_MATRIX_NEAR(kept.back().tracker_from_probe,
                       *frame.Pose(kTrackerFromProbe), 1e-6);
  }
  EXPECT_FALSE(live.RequestConfirmSuggestion(-5));
  EXPECT_NE(recorder.errors.back().find("not among the last"), std::string::npos);
  ASSERT_TRUE(live.RequestStop());
  EXPECT_EQ(live.state(), S::kStopped);
  EXPECT_EQ(live.points().size(), confirmed);
  EXPECT_GE(confirmed, 15u);
  EXPECT_LT(without_suggestion, scan.sequence.frames.size() / 2);
  const LiveCalibrationStatus& status = live.status();
  EXPECT_EQ(status.features_word, "confirmed");
  EXPECT_EQ(status.frames_segmented, 60);
  EXPECT_EQ(status.history.back().frames_used, static_cast<long long>(confirmed));
  ASSERT_TRUE(status.calibration.has_value()) << status.advice;
  EXPECT_NE(status.BriefReport().find("with confirmed"), std::string::npos);
}

// The shared fCal 2.0 calibration recording and PLUS's config, played frame by frame.
TEST(LivePointCalibrationTest, NWireFramesGiveLabelledDotsSolvedByTheNWireEngine) {
  USCAL_REQUIRE_SHARED_DATA(recording, "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha");
  USCAL_REQUIRE_SHARED_DATA(config, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const TrackedSequence sequence = ReadSequenceMetafile(recording);
  const std::string path = testing::TempDir("live_n_wire") + "/S.points.csv";
  Recorder recorder;
  LiveCalibrationComponent& live = recorder.live;
  LiveCalibrationOptions options = LiveCalibrationOptions::For(Phantom::kWire);
  options.wire_setup = LoadWirePhantomSetup(config);
  options.observations_path = path;
  ASSERT_TRUE(live.RequestSetOptions(options));
  ASSERT_TRUE(live.RequestStart());
  const size_t frames = 40;
  for (size_t i = 0; i < frames; ++i) {
    ASSERT_TRUE(live.RequestAddFrame(sequence.frames[i]));
    const LiveSegmentedFrame& newest = recorder.segmented.back();
    ASSERT_EQ(newest.index, static_cast<long long>(i));
    if (newest.wires.ok()) {
      EXPECT_EQ(newest.wires.dots.size(), 9u);
    }
    // Every frame's dots on disk as soon as it is segmented.
    EXPECT_EQ(ReadPointsCsv(path).size(), live.points().size());
  }
  ASSERT_TRUE(live.RequestStop());
  EXPECT_TRUE(recorder.errors.empty()) << recorder.errors.front();
  const TrackedPoints kept = ReadPointsCsv(path);
  ASSERT_EQ(kept.size(), live.points().size());
  EXPECT_GE(live.status().frames_with_features, 36);
  for (const TrackedPoint& dot : kept) {
    ASSERT_TRUE(dot.tracker_from_phantom.has_value()) << "the config's Phantom->Reference";
  }
  // The final calibration is the N-wire engine's on the dots kept.
  const LiveCalibrationStatus& status = live.status();
  ASSERT_TRUE(status.calibration.has_value()) << status.advice;
  EXPECT_EQ(status.engine, "N-wire, point-to-wire");
  NWireCalibrationOptions engine;
  engine.calibration.image_width = sequence.width;
  engine.calibration.image_height = sequence.height;
  const CalibrationReport batch =
      CalibrateNWirePhantom(kept, options.wire_setup->phantom, engine).report;
  // Warm-started, LM stops at a point within a small fraction of the precision of the one a
  // cold start reaches: the image corner lands at the same place.
  const Eigen::Vector4d corner(batch.corner.x(), batch.corner.y(), 0, 1);
  const double apart_mm = (status.calibration->probe_from_image.Affine() * corner -
                           batch.probe_from_image.Affine() * corner)
                              .norm();
  EXPECT_LT(apart_mm, 0.1 * batch.corner_precision_mm);
  // One frame of three Ns determines the eight unknowns: no rotation is asked for.
  for (const MotionCoverageItem& item : status.coverage) {
    if (item.unit == "deg") {
      EXPECT_EQ(item.needed, 0) << item.name;
    }
  }
}

}  // namespace
}  // namespace uscal
