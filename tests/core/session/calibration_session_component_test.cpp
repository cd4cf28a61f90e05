#include "core/session/calibration_session_component.h"

#include <gtest/gtest.h>

#include <set>

#include "core/session/session_file.h"
#include "core/simulation/demo_scans.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;

SimulationOptions SmallCambridgeScan(uint64_t seed = 7) {
  SimulationOptions options;
  options.phantom = Phantom::kCambridge;
  options.frames = 24;
  options.seed = seed;
  return options;
}

// Records what the component told its observers.
struct Recorder {
  std::vector<SessionRejection> rejections;
  std::vector<std::string> errors;
  std::vector<std::pair<SessionState, SessionState>> transitions;
  int changes = 0;

  SessionEvents Events() {
    SessionEvents events;
    events.request_rejected = [this](const SessionRejection& r) { rejections.push_back(r); };
    events.error = [this](const std::string& e) { errors.push_back(e); };
    events.state_changed = [this](SessionState from, SessionInput, SessionState to) {
      transitions.push_back({from, to});
    };
    events.document_changed = [this] { ++changes; };
    return events;
  }
};

TEST(CalibrationSessionTest, LoadsTheSimulatedScanWithADefaultRoi) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded) << session.last_error();
  EXPECT_EQ(session.frame_count(), 24);
  ASSERT_TRUE(session.document().roi.has_value());
  EXPECT_TRUE(session.document().roi->ToRegion().FitsInImage(session.sequence()->width,
                                                             session.sequence()->height));
  ASSERT_TRUE(session.truth().has_value());
  EXPECT_EQ(session.document().phantom, Phantom::kCambridge);
  EXPECT_TRUE(recorder.errors.empty());
  EXPECT_GE(recorder.changes, 1);
}

TEST(CalibrationSessionTest, AMissingSequenceIsAFailureStateWithTheFileNamed) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  EXPECT_TRUE(session.RequestLoadSequence("/nonexistent/scan.igs.mha", Phantom::kSingleWall));
  EXPECT_EQ(session.state(), SessionState::kNoData);
  ASSERT_EQ(recorder.errors.size(), 1u);
  EXPECT_NE(recorder.errors[0].find("/nonexistent/scan.igs.mha"), std::string::npos)
      << recorder.errors[0];
  EXPECT_EQ(session.sequence(), nullptr);
}

TEST(CalibrationSessionTest, DetectingLinesGivesTheDetectorsRecordForEveryFrame) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  ASSERT_TRUE(session.plane().RequestDetectLines());
  ASSERT_EQ(session.state(), SessionState::kFeaturesReady) << session.last_error();
  ASSERT_EQ(session.document().lines.size(), 24u);
  ASSERT_EQ(session.plane().detections().size(), 24u);
  EXPECT_GT(session.document().AcceptedFrameCount(), 0);
  for (int i = 0; i < 24; ++i) {
    const LineRecord& record = session.document().lines[i];
    EXPECT_EQ(record.frame, i);
    EXPECT_EQ(record.accepted, session.plane().detections()[i].accepted);
    // A frame where the simulated plane is not in view has nothing to accept.
    if (session.truth()->features[i].points.empty()) {
      EXPECT_FALSE(record.accepted) << i;
    }
  }
  // The preview of a frame is the batch result of that frame.
  std::string why;
  const auto preview = session.plane().PreviewDetection(5, &why);
  ASSERT_TRUE(preview.has_value()) << why;
  EXPECT_EQ(preview->accepted, session.plane().detections()[5].accepted);
  EXPECT_DOUBLE_EQ(preview->end1.y(), session.plane().detections()[5].end1.y());
}

TEST(CalibrationSessionTest, InvalidRequestsAreRejectedWithAdvice) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  EXPECT_FALSE(session.plane().RequestDetectLines());
  EXPECT_FALSE(session.plane().RequestToggleFrame(0));
  EXPECT_FALSE(session.RequestCancel());
  EXPECT_EQ(session.state(), SessionState::kNoData);
  ASSERT_EQ(recorder.rejections.size(), 3u);
  EXPECT_EQ(recorder.rejections[0].message,
            "Detecting lines is not possible now: load a sequence or the simulated scan first.");
  EXPECT_EQ(recorder.rejections[2].message, "Cancelling is not possible now: nothing is running.");
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  EXPECT_FALSE(session.plane().RequestToggleFrame(0));
  EXPECT_EQ(recorder.rejections.back().message,
            "Accepting or rejecting a frame is not possible now: detect the lines first "
            "(Detect all).");
  // Every rejection is in the history of the machine that refused it, for replay.
  int rejected = 0;
  for (const auto& entry : session.plane().machine().history()) rejected += entry.accepted ? 0 : 1;
  EXPECT_EQ(rejected, 4);
}

TEST(CalibrationSessionTest, BadArgumentsAreErrorsThatChangeNothing) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  const RoiShape before = *session.document().roi;
  EXPECT_FALSE(session.RequestSetRoi(RoiShape::Rectangle(0, 0, 5000, 10)));
  EXPECT_NE(recorder.errors.back().find("inside the 640 x 480 image"), std::string::npos)
      << recorder.errors.back();
  LineDetectorOptions options;
  options.sigma = -1;
  EXPECT_FALSE(session.plane().RequestSetDetectorOptions(options));
  EXPECT_NE(recorder.errors.back().find("sigma"), std::string::npos);
  EXPECT_FALSE(session.RequestSetSampleFrame(24));
  EXPECT_EQ(session.document().roi->rectangle.width, before.rectangle.width);
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  SimulationOptions bad = SmallCambridgeScan();
  bad.width = -3;
  EXPECT_FALSE(session.RequestLoadSimulated(bad));
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
}

TEST(CalibrationSessionTest, NewSettingsMakeTheFeaturesStale) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  ASSERT_TRUE(session.plane().RequestDetectLines());
  ASSERT_EQ(session.state(), SessionState::kFeaturesReady);
  LineDetectorOptions options = session.document().line_detector;
  options.num_scan_lines = 30;
  ASSERT_TRUE(session.plane().RequestSetDetectorOptions(options));
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  EXPECT_TRUE(session.document().lines.empty());
  EXPECT_TRUE(session.plane().detections().empty());
  EXPECT_EQ(session.document().line_detector.num_scan_lines, 30);
}

TEST(CalibrationSessionTest, TogglingAFrameOverridesTheDetectorAndTogglesBack) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  ASSERT_TRUE(session.plane().RequestDetectLines());
  const int accepted = session.document().AcceptedFrameCount();
  int frame = 0;
  while (!session.document().lines[frame].accepted) ++frame;
  ASSERT_TRUE(session.plane().RequestToggleFrame(frame));
  EXPECT_EQ(session.document().AcceptedFrameCount(), accepted - 1);
  EXPECT_EQ(session.document().accepted_by_hand.at(frame), false);
  ASSERT_TRUE(session.plane().RequestToggleFrame(frame));
  EXPECT_EQ(session.document().AcceptedFrameCount(), accepted);
  EXPECT_TRUE(session.document().accepted_by_hand.empty());
  EXPECT_FALSE(session.plane().RequestToggleFrame(99));
}

TEST(CalibrationSessionTest, CancellingDetectionReturnsToFramesLoaded) {
  SteppedJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  EXPECT_EQ(session.state(), SessionState::kLoading);
  runner.Finish();
  ASSERT_EQ(session.state(), SessionState::kFramesLoaded);
  ASSERT_TRUE(session.plane().RequestDetectLines());
  EXPECT_EQ(session.state(), SessionState::kDetecting);
  EXPECT_TRUE(session.plane().detection_job().busy());
  EXPECT_FALSE(session.plane().RequestDetectLines());  // already running
  ASSERT_TRUE(session.RequestCancel());
  EXPECT_EQ(session.plane().detection_job().state(), JobState::kCancelling);
  runner.Finish();
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  EXPECT_EQ(session.plane().detection_job().state(), JobState::kCancelled);
  EXPECT_TRUE(session.document().lines.empty());
}

TEST(CalibrationSessionTest, RandomSampleFramesAreReproducibleFromTheSeed) {
  std::vector<int> first, second;
  for (std::vector<int>* picks : {&first, &second}) {
    InlineJobRunner runner;
    CalibrationSessionComponent session(&runner, /*sample_seed=*/42);
    ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(session.RequestRandomSampleFrame());
      picks->push_back(session.document().sample_frame);
    }
  }
  EXPECT_EQ(first, second);
  EXPECT_GT(std::set<int>(first.begin(), first.end()).size(), 1u);
}

TEST(CalibrationSessionTest, AutosavedSessionReopensWithEverythingRestored) {
  const std::string dir = testing::TempDir("session_reopen");
  const std::string path = dir + "/session.json";
  LineRecords lines;
  std::map<int, bool> by_hand;
  {
    InlineJobRunner runner;
    CalibrationSessionComponent session(&runner);
    session.SetAutosavePath(path);
    ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan(11)));
    ASSERT_TRUE(session.RequestSetRoi(RoiShape::Polygon({{60, 40}, {600, 50}, {580, 440}, {70, 430}})));
    LineDetectorOptions options = session.document().line_detector;
    options.sigma = 2.5;
    ASSERT_TRUE(session.plane().RequestSetDetectorOptions(options));
    ASSERT_TRUE(session.RequestSetSampleFrame(9));
    ASSERT_TRUE(session.plane().RequestDetectLines());
    ASSERT_TRUE(session.plane().RequestToggleFrame(3));
    lines = session.document().lines;
    by_hand = session.document().accepted_by_hand;
    // No explicit save: the autosave after the last click is what a crash would leave.
  }
  InlineJobRunner runner;
  CalibrationSessionComponent reopened(&runner);
  Recorder recorder;
  reopened.SetEvents(recorder.Events());
  ASSERT_TRUE(reopened.RequestOpenSession(path));
  EXPECT_EQ(reopened.state(), SessionState::kFeaturesReady) << reopened.last_error();
  const SessionDocument& d = reopened.document();
  EXPECT_EQ(d.source.simulation.seed, 11u);
  ASSERT_TRUE(d.roi.has_value());
  EXPECT_EQ(d.roi->kind, RoiKind::kPolygon);
  EXPECT_EQ(d.roi->polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(d.line_detector.sigma, 2.5);
  EXPECT_EQ(d.sample_frame, 9);
  EXPECT_EQ(d.accepted_by_hand, by_hand);
  ASSERT_EQ(d.lines.size(), lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(d.lines[i].accepted, lines[i].accepted);
    EXPECT_DOUBLE_EQ(d.lines[i].y1, lines[i].y1);
  }
  // The simulator reproduces the same frames from the stored seed.
  std::string why;
  EXPECT_DOUBLE_EQ(reopened.plane().PreviewDetection(5, &why)->end1.y(), lines[5].y1);
  EXPECT_TRUE(recorder.errors.empty());
}

TEST(CalibrationSessionTest, ABrokenSessionFileIsRefusedInOneLine) {
  const std::string dir = testing::TempDir("session_broken");
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  EXPECT_FALSE(session.RequestOpenSession(dir + "/absent.json"));
  EXPECT_EQ(session.state(), SessionState::kNoData);
  ASSERT_EQ(recorder.errors.size(), 1u);
  EXPECT_NE(recorder.errors[0].find("absent.json"), std::string::npos);
  EXPECT_EQ(recorder.errors[0].find('\n'), std::string::npos);
}

}  // namespace
}  // namespace uscal

namespace uscal {
namespace {

TEST(CalibrationSessionTest, CalibratesTheDemoCambridgeScanNearTheTruth) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCambridge)));
  ASSERT_TRUE(session.plane().RequestDetectLines());
  ASSERT_TRUE(session.calibration().RequestCalibrate());
  ASSERT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();
  ASSERT_TRUE(session.calibration().report().has_value());
  const CalibrationReport& report = *session.calibration().report();
  EXPECT_EQ(report.method, "cambridge");
  EXPECT_LT(report.rms_mm, 2.0);
  // Where the image corner lands in the Probe frame, calibrated vs true.
  const ProbeFromImage& truth = session.truth()->probe_from_image;
  const Eigen::Vector3d corner_error = report.probe_from_image.PointInProbe(639, 479) -
                                       truth.PointInProbe(639, 479);
  EXPECT_LT(corner_error.norm(), 3.0) << report.BriefReport();
  ASSERT_TRUE(session.document().result.has_value());
  EXPECT_MATRIX_NEAR(session.document().result->probe_from_image,
                     report.probe_from_image.Matrix4(), 0);
  // A verdict changed by hand makes the calibration stale.
  ASSERT_TRUE(session.plane().RequestToggleFrame(0));
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady);
  EXPECT_FALSE(session.calibration().report().has_value());
}

TEST(CalibrationSessionTest, CalibrateBeforeDetectionIsRejectedWithAdvice) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  EXPECT_FALSE(session.calibration().RequestCalibrate());
  ASSERT_TRUE(session.RequestLoadSimulated(SmallCambridgeScan()));
  EXPECT_FALSE(session.calibration().RequestCalibrate());
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  ASSERT_EQ(recorder.rejections.size(), 2u);
  EXPECT_EQ(recorder.rejections[1].message,
            "Calibrating is not possible now: detect the lines first (Detect all).");
  EXPECT_EQ(recorder.rejections[1].state, SessionState::kFramesLoaded);
  EXPECT_EQ(recorder.rejections[1].input, SessionInput::kRequestCalibrate);
}

TEST(CalibrationSessionTest, DegenerateMotionIsACalibrationFailureWithAdvice) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  Recorder recorder;
  session.SetEvents(recorder.Events());
  SimulationOptions options = DemoOptions(Phantom::kCambridge);
  options.protocol = ScanProtocol::kTranslationOnly;
  ASSERT_TRUE(session.RequestLoadSimulated(options));
  ASSERT_TRUE(session.plane().RequestDetectLines());
  ASSERT_EQ(session.state(), SessionState::kFeaturesReady);
  EXPECT_TRUE(session.calibration().RequestCalibrate());  // accepted: the attempt itself fails
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady);
  EXPECT_EQ(session.calibration().calibration_job().state(), JobState::kFailed);
  ASSERT_FALSE(recorder.errors.empty());
  EXPECT_EQ(recorder.errors.back().rfind("calibration failed: ", 0), 0u) << recorder.errors.back();
  EXPECT_FALSE(session.calibration().report().has_value());
}

TEST(CalibrationSessionTest, AReopenedCalibratedSessionHasTheSameCalibration) {
  const std::string path = testing::TempDir("session_calibrated") + "/session.json";
  Eigen::Matrix4d calibrated;
  {
    InlineJobRunner runner;
    CalibrationSessionComponent session(&runner);
    session.SetAutosavePath(path);
    ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCambridge)));
    ASSERT_TRUE(session.plane().RequestDetectLines());
    ASSERT_TRUE(session.calibration().RequestCalibrate());
    ASSERT_EQ(session.state(), SessionState::kCalibrated);
    calibrated = session.calibration().report()->probe_from_image.Matrix4();
  }
  EXPECT_EQ(ReadSessionFile(path).state, "Calibrated");
  InlineJobRunner runner;
  CalibrationSessionComponent reopened(&runner);
  ASSERT_TRUE(reopened.RequestOpenSession(path));
  ASSERT_EQ(reopened.state(), SessionState::kCalibrated) << reopened.last_error();
  EXPECT_MATRIX_NEAR(reopened.calibration().report()->probe_from_image.Matrix4(), calibrated, 1e-9);
}

}  // namespace
}  // namespace uscal
