// The Live tab on the simulated device pair (issue 9): connect, frames and rates shown,
// record to a file that reads back with those frames, open it in the calibration session;
// the buttons follow the acquisition machine, invalid requests are refused and shown.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "core/io/sequence_metafile.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/live_source_form.h"
#include "ui/live_view_widget.h"
#include "ui/pivot_panel.h"

namespace uscal::ui {
namespace {

using testing::Find;

constexpr int kTimeoutMs = 60000;
constexpr long long kFramesToRecord = 12;

QString Text(MainWindow& window, const char* name) { return Find<QLabel>(window, name)->text(); }
bool Enabled(MainWindow& window, const char* name) {
  return Find<QPushButton>(window, name)->isEnabled();
}

// Waits until the view shows `state` (its buttons change with the label), with or without a
// note ("Connected (the source has ended)").
bool WaitForLiveState(MainWindow& window, AcquisitionState state) {
  const QString shown = QString("State: %1").arg(AcquisitionStateName(state));
  return QTest::qWaitFor([&] {
    const QString text = Text(window, "liveStateLabel");
    return text == shown || text.startsWith(shown + " (");
  }, kTimeoutMs);
}

// Shows the window on the Live tab with the simulated pair at 4 x real time, and connects.
void ConnectSimulated(MainWindow& window) {
  window.show();
  window.activateWindow();  // the space bar is a shortcut of the active window's Live tab
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  window.ShowTab(MainWindow::Tab::kLive);
  Find<QDoubleSpinBox>(window, "liveSpeed")->setValue(4);
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kConnected)) << Text(window, "liveMessageLabel").toStdString();
}

TEST(LiveViewTest, RecordsTheSimulatedPairAndOpensTheRecordingForCalibration) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_view");
  const std::string path = dir + "/live.igs.mha";
  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  // Idle: only connecting is possible.
  EXPECT_TRUE(Enabled(window, "liveConnectButton"));
  EXPECT_FALSE(Enabled(window, "liveRecordButton"));
  EXPECT_FALSE(Enabled(window, "liveCaptureModeButton"));
  EXPECT_FALSE(Enabled(window, "liveStopButton"));
  EXPECT_FALSE(Enabled(window, "liveDisconnectButton"));
  EXPECT_EQ(Text(window, "liveStateLabel"), "State: Idle");
  ConnectSimulated(window);

  // Frames flow: the image, the rates, the pose named with its frames.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Text(window, "liveFrameRateLabel").endsWith("frames/s"); }, kTimeoutMs))
      << Text(window, "liveFrameRateLabel").toStdString();
  EXPECT_TRUE(Text(window, "liveTrackerRateLabel").endsWith("Hz"));
  ASSERT_TRUE(window.live_controller()->latest_frame().has_value());
  EXPECT_GT(window.live_controller()->latest_frame()->image.width(), 0);
  EXPECT_TRUE(Text(window, "livePoseReadout").startsWith("tracker_from_probe (ProbeToTracker) at "))
      << Text(window, "livePoseReadout").toStdString();
  EXPECT_TRUE(Text(window, "liveHealthLabel").contains("connected"))
      << Text(window, "liveHealthLabel").toStdString();
  EXPECT_TRUE(Enabled(window, "liveRecordButton"));
  EXPECT_TRUE(Enabled(window, "liveDisconnectButton"));
  EXPECT_FALSE(Enabled(window, "liveConnectButton"));
  EXPECT_FALSE(Enabled(window, "liveCaptureButton"));
  EXPECT_FALSE(Enabled(window, "liveStopButton"));

  // Record continuously, stop after some frames.
  Find<QLineEdit>(window, "liveRecordingPath")->setText(QString::fromStdString(path));
  QTest::mouseClick(Find<QPushButton>(window, "liveRecordButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kRecording));
  EXPECT_FALSE(Enabled(window, "liveRecordButton"));
  EXPECT_FALSE(Enabled(window, "liveDisconnectButton"));
  EXPECT_TRUE(Enabled(window, "liveStopButton"));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window.live_controller()->stats().frames_recorded >= kFramesToRecord; }, kTimeoutMs));
  QTest::mouseClick(Find<QPushButton>(window, "liveStopButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kConnected));
  const long long recorded = window.live_controller()->stats().frames_recorded;
  EXPECT_GE(recorded, kFramesToRecord);
  QTest::qWait(50);  // the last stats reach the labels through queued calls
  EXPECT_TRUE(Text(window, "liveCountersLabel").contains(QString("%1 recorded").arg(recorded)))
      << Text(window, "liveCountersLabel").toStdString();

  const TrackedSequence sequence = ReadSequenceMetafile(path);
  ASSERT_EQ(static_cast<long long>(sequence.frames.size()), recorded);
  for (const TrackedFrame& frame : sequence.frames) {
    EXPECT_EQ(frame.image.width(), sequence.width);
    EXPECT_EQ(frame.image.height(), sequence.height);
  }

  // From scanning to calibrating: the recording becomes the session's data, with the
  // phantom of the recording (the simulated source's), whatever step 1 shows (issue 18).
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  auto* open = Find<QPushButton>(window, "liveOpenRecordingButton");
  ASSERT_TRUE(open->isVisible());
  QTest::mouseClick(open, Qt::LeftButton);
  ASSERT_TRUE(testing::WaitForState(window, SessionState::kFramesLoaded))
      << window.controller()->session().last_error();
  EXPECT_EQ(window.controller()->session().frame_count(), recorded);
  EXPECT_EQ(window.controller()->session().document().phantom, Phantom::kCambridge);

  QTest::mouseClick(Find<QPushButton>(window, "liveDisconnectButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kIdle));
  EXPECT_TRUE(Enabled(window, "liveConnectButton"));
  EXPECT_FALSE(Enabled(window, "liveRecordButton"));
}

// The tracker alone: the simulated stylus pivoting in its divot, recorded pose by pose
// ("poses only"), then pivot-calibrated from the Live tab in one click.
TEST(LiveViewTest, RecordsAStylusPoseByPoseAndPivotCalibratesTheRecording) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_pivot");
  const std::string path = dir + "/pivot.igs.mha";
  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  Find<QLineEdit>(window, "liveSourceAddress")->setText("pivot");
  Find<QLineEdit>(window, "livePosesOnly")->setText("StylusToTracker");
  Find<QLineEdit>(window, "liveRecordingPath")->setText(QString::fromStdString(path));
  ConnectSimulated(window);
  QTest::mouseClick(Find<QPushButton>(window, "liveRecordButton"), Qt::LeftButton);
  // The simulated stylus makes 40 poses and ends: the recording stops by itself, and the
  // component is then in its SourceEnded state.
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kRecording));
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kSourceEnded))
      << Text(window, "liveStateLabel").toStdString() << ": "
      << Text(window, "liveMessageLabel").toStdString();
  EXPECT_TRUE(
      Text(window, "livePoseReadout").startsWith("tracker_from_stylus (StylusToTracker) at "))
      << Text(window, "livePoseReadout").toStdString();
  const long long recorded = window.live_controller()->stats().frames_recorded;
  EXPECT_GE(recorded, 30);
  const TrackedSequence sequence = ReadSequenceMetafile(path);
  EXPECT_EQ(static_cast<long long>(sequence.frames.size()), recorded);
  EXPECT_EQ(sequence.width, 0) << "poses only: no images";

  // A recording of poses is a pivot calibration's input, not a scan to calibrate.
  EXPECT_FALSE(Find<QPushButton>(window, "liveOpenRecordingButton")->isVisible());
  auto* pivot_button = Find<QPushButton>(window, "livePivotRecordingButton");
  ASSERT_TRUE(pivot_button->isVisible());
  EXPECT_TRUE(pivot_button->text().contains(QString("(%1 poses)").arg(recorded)))
      << pivot_button->text().toStdString();
  QTest::mouseClick(pivot_button, Qt::LeftButton);
  const PivotCalibrationComponent& pivot = window.evaluation_controller()->pivot();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return pivot.job().job().state() == JobState::kSucceeded; }, kTimeoutMs))
      << pivot.job().last_error();
  EXPECT_EQ(Find<QLineEdit>(window, "pivotPath")->text().toStdString(), path);
  EXPECT_EQ(Find<QLineEdit>(window, "pivotTool")->text(), "Stylus");
  ASSERT_TRUE(pivot.report());
  // The simulator's tip (kTipInStylus: 2, -3, -150 mm) under its default tracker noise
  // (about 0.5 mm per axis over the poses, so the tip is known to a few tenths).
  EXPECT_LT((pivot.report()->tip_in_tool - Eigen::Vector3d(2, -3, -150)).norm(), 1.0)
      << pivot.report()->tip_in_tool.transpose();
  QTest::mouseClick(Find<QPushButton>(window, "liveDisconnectButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kIdle));
}

TEST(LiveViewTest, InvalidRequestsAreRefusedAndShownAndTriggersCapture) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_invalid");
  MainWindow window;
  // Recording before connecting: refused in words.
  window.live_controller()->RequestStartRecording(QString::fromStdString(dir + "/no.igs.mha"));
  EXPECT_EQ(Text(window, "liveMessageLabel"), "Recording is not possible now (state Idle): connect first.");
  // A source that cannot be built: one line, still Idle.
  Find<LiveViewWidget>(window, "liveView")->source_form()->SetKind(LiveSourceKind::kOpenIgtLink);
  Find<QLineEdit>(window, "liveSourceAddress")->setText("localhost:notaport");
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  EXPECT_TRUE(Text(window, "liveMessageLabel").startsWith("--igtl: ")) << Text(window, "liveMessageLabel").toStdString();
  EXPECT_EQ(window.live_controller()->state(), AcquisitionState::kIdle);
  Find<LiveViewWidget>(window, "liveView")->source_form()->SetKind(LiveSourceKind::kSimulated);
  ConnectSimulated(window);

  // The space bar while merely connected: a trigger (the indicator counts it) that the
  // machine refuses.
  Find<LiveViewWidget>(window, "liveView")->setFocus();
  QTest::keyClick(Find<LiveViewWidget>(window, "liveView"), Qt::Key_Space);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Text(window, "liveMessageLabel").startsWith("Capturing a frame is not possible now"); },
      kTimeoutMs))
      << Text(window, "liveMessageLabel").toStdString();
  EXPECT_EQ(Text(window, "liveMessageLabel"),
            "Capturing a frame is not possible now (state Connected): start a recording (Record or "
            "Capture on trigger) first.");
  EXPECT_EQ(window.live_controller()->stats().frames_recorded, 0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return Text(window, "liveTriggerIndicator").endsWith(": 1"); }, kTimeoutMs));

  // Capture on trigger: the Capture button and the space bar each record one frame.
  Find<QLineEdit>(window, "liveRecordingPath")->setText(QString::fromStdString(dir + "/captured.igs.mha"));
  QTest::mouseClick(Find<QPushButton>(window, "liveCaptureModeButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kCapturing));
  EXPECT_TRUE(Enabled(window, "liveCaptureButton"));
  EXPECT_FALSE(Enabled(window, "liveRecordButton"));
  QTest::mouseClick(Find<QPushButton>(window, "liveCaptureButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.live_controller()->stats().frames_recorded == 1; }, kTimeoutMs));
  Find<LiveViewWidget>(window, "liveView")->setFocus();
  QTest::keyClick(Find<LiveViewWidget>(window, "liveView"), Qt::Key_Space);
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.live_controller()->stats().frames_recorded == 2; }, kTimeoutMs));
  // A second recording while capturing is refused.
  window.live_controller()->RequestStartRecording(QString::fromStdString(dir + "/second.igs.mha"));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Text(window, "liveMessageLabel").startsWith("Recording is not possible now (state Capturing)"); },
      kTimeoutMs))
      << Text(window, "liveMessageLabel").toStdString();
  QTest::mouseClick(Find<QPushButton>(window, "liveStopButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForLiveState(window, AcquisitionState::kConnected));
  EXPECT_EQ(ReadSequenceMetafile(dir + "/captured.igs.mha").frames.size(), 2u);
}

}  // namespace
}  // namespace uscal::ui
