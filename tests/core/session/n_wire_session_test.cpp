// The calibration session for a PLUS N-wire user (issue 17, item 6), through the
// component's requests: PLUS's device set as the phantom definition, the recording
// segmented on loading (a blanked frame is rejected with its reason), the dots automatic
// until edited, the phantom's pose from ReferenceToTracker x Phantom->Reference, and the
// session file keeping the device set, the segmentation's mark and the validation recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/io/plus_config.h"
#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/session/n_wire_session.h"
#include "core/session/session_file.h"
#include "core/simulation/demo_scans.h"
#include "core/util/errors.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";
constexpr const char* kCalibration = "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha";
constexpr int kFrames = 12;
constexpr int kBlankFrame = 5;

// The first frames of PLUS's calibration recording, one of them blanked (a frame without
// the phantom, as when the probe is lifted).
std::string ShortRecordingWithABlankFrame(const std::string& dir) {
  TrackedSequence sequence = ReadSequenceMetafile(testing::SharedDataPath(kCalibration));
  sequence.frames.resize(kFrames);
  GrayImage blank = sequence.frames[kBlankFrame].image.Clone();
  std::memset(blank.mutable_data(), 0, blank.size_bytes());
  sequence.frames[kBlankFrame].image = blank;
  const std::string path = dir + "/short.igs.mha";
  WriteSequenceMetafile(sequence, path);
  return path;
}

TEST(NWireSessionTest, SegmentsOnLoadingRejectsABlankFrameWithItsReasonAndKeepsEdits) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("NWireSession");
  const std::string recording = ShortRecordingWithABlankFrame(dir);
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  session.SetAutosavePath(dir + "/session.json");
  ASSERT_TRUE(session.RequestSetPhantomDefinition(config)) << session.last_error();
  ASSERT_TRUE(session.RequestLoadSequence(recording, Phantom::kWire)) << session.last_error();
  const SessionDocument& document = session.document();
  ASSERT_TRUE(document.wires_segmented) << session.last_error();
  EXPECT_TRUE(session.points().SegmentsAutomatically());
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady);
  EXPECT_EQ(session.points().segmentation_summary().rfind("12 frames: 11 segmented", 0), 0u)
      << session.points().segmentation_summary();
  EXPECT_EQ(session.points().suggested_frame_count(), 0) << "no suggestions: the dots are found";

  // The blank frame: skipped, with why.
  EXPECT_TRUE(document.annotations.at(kBlankFrame).skipped);
  EXPECT_EQ(session.points().SegmentationOf(kBlankFrame).rfind("too_few_dots", 0), 0u)
      << session.points().SegmentationOf(kBlankFrame);
  // The others: nine dots, one per wire, automatic, with the registered phantom's pose.
  const PlusConfiguration plus = ReadPlusConfiguration(config);
  const Eigen::Matrix4d reference_from_phantom = *plus.ReferenceFromPhantom();
  for (int frame = 0; frame < kFrames; ++frame) {
    if (frame == kBlankFrame) continue;
    const FrameAnnotation& annotation = document.annotations.at(frame);
    ASSERT_EQ(annotation.points.size(), 9u) << frame;
    EXPECT_TRUE(std::all_of(annotation.points.begin(), annotation.points.end(),
                            [](const AnnotatedPoint& p) { return p.from_suggestion; }));
  }
  const TrackedPoints dots = session.points().AnnotatedPoints().points;
  ASSERT_EQ(dots.size(), 9u * (kFrames - 1));
  const Eigen::Matrix4d tracker_from_reference =
      *session.sequence()->frames[dots[0].frame].Pose(kTrackerFromReference);
  ASSERT_TRUE(dots[0].tracker_from_phantom);
  EXPECT_LT(testing::MaxAbsDiff(*dots[0].tracker_from_phantom,
                                tracker_from_reference * reference_from_phantom),
            1e-9);

  // An edit is the user's: no longer automatic; undo brings the automatic dot back.
  const AnnotatedPoint first = document.annotations.at(0).points[0];
  ASSERT_TRUE(session.points().RequestAnnotate(0, first.u + 2, first.v, first.label));
  EXPECT_FALSE(document.annotations.at(0).Find(first.label)->from_suggestion);
  ASSERT_TRUE(session.points().RequestUndo());
  EXPECT_TRUE(document.annotations.at(0).Find(first.label)->from_suggestion);
  ASSERT_TRUE(session.points().RequestRedo());
  const FrameAnnotations edited = document.annotations;

  // The validation recording must exist; it is kept in the session.
  EXPECT_FALSE(session.calibration().RequestSetValidationRecording(dir + "/none.igs.mha"));
  EXPECT_NE(session.last_error().find("no such file"), std::string::npos) << session.last_error();
  ASSERT_TRUE(session.calibration().RequestSetValidationRecording(recording));

  // Reopened: the device set, the mark and the edit come back; the segmentation runs again
  // for the frames' reasons but changes no annotation.
  CalibrationSessionComponent reopened(&runner);
  ASSERT_TRUE(reopened.RequestOpenSession(dir + "/session.json")) << reopened.last_error();
  EXPECT_EQ(reopened.document().plus_configuration, document.plus_configuration);
  EXPECT_TRUE(reopened.document().wires_segmented);
  EXPECT_TRUE(reopened.document().annotations == edited);
  EXPECT_EQ(reopened.points().SegmentationOf(kBlankFrame),
            session.points().SegmentationOf(kBlankFrame));
  EXPECT_TRUE(reopened.points().CanUndo());
  EXPECT_EQ(reopened.document().validation_path, recording);
}

TEST(NWireSessionTest, ACancelledSegmentationLeavesTheFramesToTheUserAndCanBeRestarted) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("NWireSessionCancel");
  const std::string recording = ShortRecordingWithABlankFrame(dir);
  testing::SteppedJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestSetPhantomDefinition(config)) << session.last_error();
  ASSERT_TRUE(session.RequestLoadSequence(recording, Phantom::kWire));
  runner.Finish();  // loaded; the segmentation waits to run
  ASSERT_EQ(session.state(), SessionState::kFramesLoaded) << session.last_error();
  ASSERT_TRUE(session.points().segmentation_busy());
  EXPECT_TRUE(session.points().RequestCancelSegmentation());
  while (!runner.idle()) runner.Finish();
  EXPECT_FALSE(session.points().segmentation_busy());
  EXPECT_FALSE(session.document().wires_segmented);
  EXPECT_TRUE(session.document().annotations.empty());
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  EXPECT_NE(session.points().segmentation_summary().find("cancelled"), std::string::npos);
  EXPECT_FALSE(session.points().RequestCancelSegmentation()) << "nothing to cancel";

  // Giving the definition again segments again.
  ASSERT_TRUE(session.RequestSetPhantomDefinition(config)) << session.last_error();
  while (!runner.idle()) runner.Finish();
  EXPECT_TRUE(session.document().wires_segmented);
  EXPECT_EQ(session.points().Progress().annotated, kFrames - 1);
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady);
}

TEST(NWireSessionTest, AValidationRecordingIsForNWireRecordings) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  EXPECT_FALSE(session.calibration().RequestSetValidationRecording("/no/such.igs.mha"));
  EXPECT_NE(session.last_error().find("N-wire"), std::string::npos) << session.last_error();
}

TEST(NWireSessionTest, SessionFileKeepsTheDeviceSetAndRefusesABrokenOne) {
  const std::string dir = testing::TempDir("NWireSessionFile");
  SessionDocument document;
  document.source.kind = DataSourceKind::kSequenceFile;
  document.source.sequence_path = dir + "/cal.igs.mha";
  document.phantom = Phantom::kWire;
  document.phantom_definition = BuiltInThreeWirePhantom();
  document.phantom_definition_path = dir + "/PlusDeviceSet.xml";
  document.plus_configuration = "<PlusConfiguration version=\"2.1\"></PlusConfiguration>\n";
  document.wires_segmented = true;
  document.validation_path = dir + "/val.igs.mha";
  WriteSessionFile(document, dir + "/s.json");
  const SessionDocument read = ReadSessionFile(dir + "/s.json");
  EXPECT_EQ(read.plus_configuration, document.plus_configuration);
  EXPECT_TRUE(read.wires_segmented);
  EXPECT_EQ(read.validation_path, document.validation_path);

  document.plus_configuration = "<PlusConfiguration><Unclosed";
  WriteSessionFile(document, dir + "/broken.json");
  try {
    ReadSessionFile(dir + "/broken.json");
    FAIL() << "a broken device set was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phantom_definition.plus_configuration"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace uscal
