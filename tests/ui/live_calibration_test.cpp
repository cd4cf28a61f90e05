// The Live tab's live calibration (issue 20) on the simulated operator who first slides the
// probe without tilting it and then follows the advice: while the motion is poor the panel
// names the missing motion and does not say good enough; the coverage bars and the precision
// chart fill; with "stop when good enough" the recording stops by itself at the target, every
// recorded frame is in the observations, and the calibration opens in the session for review.
// Killed mid-scan (SIGKILL, a child process), the recording and the observations are readable
// and the next window on the same session offers the calibration of what was kept.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QTabWidget>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "core/io/lines_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/truth_json.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/coverage_bars_widget.h"
#include "ui/live_calibration_panel.h"
#include "core/session/live_run_marker.h"
#include "ui/live_source_form.h"
#include "ui/live_view_widget.h"
#include "ui/precision_chart_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

constexpr int kTimeoutMs = 240000;
constexpr const char* kChildVariable = "USCAL_LIVE_CALIBRATION_CHILD_DIR";
// The kill comes once this many frames are recorded: enough for a calibration at speed 4.
constexpr long long kFramesBeforeKill = 260;

QString Text(MainWindow& window, const char* name) { return Find<QLabel>(window, name)->text(); }

LiveCalibrationPanel* Panel(MainWindow& window) {
  return Find<LiveCalibrationPanel>(window, "liveCalibrationPanel");
}

// The window on `session`, the Live tab on its live calibration page, the simulated
// Cambridge scan of `protocol` at `speed` connected, recording to `recording`.
void ConnectOperator(MainWindow& window, const std::string& session, const char* protocol,
                     double speed, const std::string& recording) {
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_NE(window.OpenSession(QString::fromStdString(session), WhenLocked::kOpenReadOnly),
            SessionKeeper::Outcome::kLocked);
  window.ShowTab(MainWindow::Tab::kLive);
  Find<QTabWidget>(window, "liveDetailTabs")->setCurrentIndex(1);
  Find<QComboBox>(window, "liveProtocol")->setCurrentText(protocol);
  Find<QDoubleSpinBox>(window, "liveSpeed")->setValue(speed);
  Find<QLineEdit>(window, "liveRecordingPath")->setText(QString::fromStdString(recording));
  EXPECT_FALSE(Find<QPushButton>(window, "liveCalibrateButton")->isEnabled()) << "not connected";
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window.live_controller()->state() == AcquisitionState::kConnected; },
      kTimeoutMs));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Find<QPushButton>(window, "liveCalibrateButton")->isEnabled(); }, kTimeoutMs));
}

TEST(LiveCalibrationTest, SignalWordsFollowTheStatus) {
  LiveCalibrationStatus status;
  EXPECT_TRUE(LiveSignalText(status).startsWith("Live calibrate: connect"));
  status.state = LiveState::kCollecting;
  status.frames_with_features = 12;
  EXPECT_EQ(LiveSignalText(status), "Keep scanning: not determined yet (12 frames with lines).");
  status.precision_mm = 0.83;
  status.scaled_condition = 140;
  EXPECT_EQ(
      LiveSignalText(status),
      "Keep scanning: 0.830 mm predicted, target 0.500 mm; condition 140 (below 100 needed).");
  status.precision_mm = 0.4971;
  status.scaled_condition = 35;
  status.good_enough = true;
  EXPECT_EQ(LiveSignalText(status),
            "GOOD ENOUGH: 0.497 mm predicted (target 0.500 mm), condition 35. You can stop.");
  status.state = LiveState::kStopped;
  EXPECT_TRUE(LiveSignalText(status).startsWith("Stopped: the data could not determine"))
      << "no calibration kept";
}

TEST(LiveCalibrationTest, CoverageBarsShowMeasuredAgainstNeeded) {
  CoverageBarsWidget bars;
  MotionCoverage coverage;
  coverage.rotation_about_lateral_deg = 5;
  coverage.rotation_about_elevation_deg = 40;
  coverage.depth_fraction = 0.15;
  // Needs of the test's own (the phantoms' come from a sweep and may change).
  CoverageNeeds needs;
  needs.tilt_deg = needs.rock_deg = needs.twist_deg = 20;
  needs.depth_fraction = needs.lateral_fraction = 0.3;
  const std::vector<MotionCoverageItem> items = CompareCoverage(coverage, needs);
  bars.SetCoverage(items, false);
  EXPECT_EQ(bars.RowText(0).toStdString(), "tilt: - of 20 deg");
  EXPECT_EQ(bars.RowFill(0), 0);
  bars.SetCoverage(items, true);
  EXPECT_EQ(bars.RowText(0).toStdString(), "tilt: 5.0 of 20 deg");
  EXPECT_EQ(bars.RowFill(0), 250);
  EXPECT_EQ(bars.RowText(1).toStdString(), "rock: 40.0 of 20 deg  ok");
  EXPECT_EQ(bars.RowFill(1), 1000);
  EXPECT_EQ(bars.RowText(3).toStdString(), "depth: 15 of 30 % of the image");
  EXPECT_EQ(bars.RowFill(3), 500);
  // A motion not needed at all says so instead of "of 0".
  needs.twist_deg = 0;
  coverage.rotation_about_beam_deg = 111.1;
  coverage.axes_turned = 2;
  bars.SetCoverage(CompareCoverage(coverage, needs), true);
  EXPECT_EQ(bars.RowText(2).toStdString(), "twist: 111.1 deg, none needed  ok");
  EXPECT_EQ(bars.RowFill(2), 1000);
}

TEST(LiveCalibrationTest, PoorThenGoodOperatorStopsWhenGoodEnoughAndOpensForReview) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_calibration");
  const std::string session = dir + "/session.json";
  const std::string recording = dir + "/live.igs.mha";
  MainWindow window;
  ConnectOperator(window, session, "operator-translation-first", 3, recording);
  LiveCalibrationController* live = window.live_calibration_controller();
  // A malformed ROI is refused in words, and nothing starts.
  Find<QLineEdit>(window, "liveCalibrateRoi")->setText("10, 20, 30");
  QTest::mouseClick(Find<QPushButton>(window, "liveCalibrateButton"), Qt::LeftButton);
  EXPECT_TRUE(Text(window, "liveMessageLabel").contains("four whole numbers"))
      << Text(window, "liveMessageLabel").toStdString();
  EXPECT_EQ(live->state(), LiveState::kIdle);
  EXPECT_EQ(window.live_controller()->state(), AcquisitionState::kConnected);
  Find<QLineEdit>(window, "liveCalibrateRoi")->clear();
  Find<QCheckBox>(window, "liveCalibrateStopWhenGood")->setChecked(true);
  QTest::mouseClick(Find<QPushButton>(window, "liveCalibrateButton"), Qt::LeftButton);
  ASSERT_NE(live->state(), LiveState::kIdle) << Text(window, "liveMessageLabel").toStdString();
  EXPECT_TRUE(QFile::exists(QString::fromStdString(LiveRunMarkerPath(session))));

  // The poor motion (translation only): a few solves in, the panel names the missing tilt,
  // its bar is not full, and the signal says to keep scanning.
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->status().solves_done >= 3; }, kTimeoutMs));
  const QString advice = Panel(window)->advice_text();
  EXPECT_TRUE(advice.contains("tilt")) << advice.toStdString();
  EXPECT_EQ(advice.toStdString(), "Advice: " + live->status().advice);
  const auto* bars = Find<CoverageBarsWidget>(window, "liveCoverageBars");
  EXPECT_LT(bars->RowFill(0), 1000) << bars->RowText(0).toStdString();
  EXPECT_FALSE(bars->RowText(0).endsWith("ok")) << bars->RowText(0).toStdString();
  EXPECT_TRUE(Panel(window)->signal_text().startsWith("Keep scanning"))
      << Panel(window)->signal_text().toStdString();
  // The video carries the newest segmented frame's detected line.
  EXPECT_TRUE(window.findChild<ImageView*>("liveImageView")->detection().has_value());

  // The operator follows the advice: good enough, and the recording stops by itself.
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->state() == LiveState::kStopped; }, kTimeoutMs))
      << Panel(window)->signal_text().toStdString();
  const LiveCalibrationStatus& status = live->status();
  ASSERT_TRUE(status.good_enough) << status.BriefReport();
  ASSERT_TRUE(status.calibration.has_value());
  EXPECT_LT(*status.precision_mm, 0.5);
  EXPECT_TRUE(Panel(window)->signal_text().contains(": good enough"))
      << Panel(window)->signal_text().toStdString();
  for (int row = 0; row < CoverageBarsWidget::kRows; ++row) {
    EXPECT_TRUE(bars->RowText(row).endsWith("ok")) << bars->RowText(row).toStdString();
  }
  EXPECT_GE(Find<PrecisionChartWidget>(window, "livePrecisionChartWidget")->point_count(), 3);
  EXPECT_FALSE(QFile::exists(QString::fromStdString(LiveRunMarkerPath(session))));

  // No frame lost: the recording, the observations and the component hold the same frames.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window.live_controller()->state() == AcquisitionState::kConnected; },
      kTimeoutMs));
  const TrackedSequence recorded = ReadSequenceMetafile(recording);
  const LineRecords observations = ReadLinesCsv(PathBesideSequence(recording, ".lines.csv"));
  EXPECT_EQ(static_cast<long long>(recorded.frames.size()),
            window.live_controller()->stats().frames_recorded);
  EXPECT_EQ(static_cast<long long>(recorded.frames.size()), status.frames_received);
  EXPECT_EQ(static_cast<long long>(observations.size()), status.frames_received);
  // The live calibration itself is kept beside them, as `uscal record --calibration-out`
  // and `--report` write it.
  EXPECT_TRUE(
      QFile::exists(QString::fromStdString(PathBesideSequence(recording, ".calibration.xml"))));
  EXPECT_TRUE(QFile::exists(QString::fromStdString(PathBesideSequence(recording, ".live.json"))));
  EXPECT_TRUE(Text(window, "liveMessageLabel").startsWith("Kept beside the recording"))
      << Text(window, "liveMessageLabel").toStdString();

  // The calibration opens in the session: the recording, its lines and its calibration.
  auto* review = Find<QPushButton>(window, "liveReviewCalibrationButton");
  ASSERT_TRUE(review->isVisible());
  EXPECT_FALSE(Find<QPushButton>(window, "liveOpenRecordingButton")->isVisible());
  QTest::mouseClick(review, Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated, kTimeoutMs))
      << window.controller()->session().last_error();
  EXPECT_EQ(window.controller()->session().frame_count(), static_cast<int>(recorded.frames.size()));
  EXPECT_EQ(window.controller()->session().document().phantom, Phantom::kCambridge);
  EXPECT_EQ(window.current_tab(), MainWindow::Tab::kResults);
  // The session's calibration is the live one: the same frames, lines and engine, so the
  // image corner lies where the live calibration put it, well within its predicted precision.
  const auto& reviewed = window.controller()->session().calibration().report();
  ASSERT_TRUE(reviewed.has_value());
  const double w = recorded.width, h = recorded.height;
  EXPECT_LT((reviewed->probe_from_image.PointInProbe(w, h) -
             status.calibration->probe_from_image.PointInProbe(w, h))
                .norm(),
            *status.precision_mm);
}

// The real water-tank recording played back as a live source: its probe barely rotates, so
// the panel names the missing tilt and never says good enough (nor claims a precision the
// data cannot give).
TEST(LiveCalibrationTest, WaterTankPlaybackSaysTiltIsMissing) {
  USCAL_REQUIRE_SHARED_DATA(water_tank, "WaterTankBottomTranslationCombined.igs.mha");
  const std::string dir = ::uscal::testing::TempDir("gui_live_calibration_water_tank");
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.ShowTab(MainWindow::Tab::kLive);
  Find<QTabWidget>(window, "liveDetailTabs")->setCurrentIndex(1);
  Find<LiveViewWidget>(window, "liveView")->source_form()->SetKind(LiveSourceKind::kPlayback);
  Find<QLineEdit>(window, "liveSourceAddress")->setText(QString::fromStdString(water_tank));
  Find<QDoubleSpinBox>(window, "liveSpeed")->setValue(4);
  Find<QLineEdit>(window, "liveRecordingPath")
      ->setText(QString::fromStdString(dir + "/tank.igs.mha"));
  auto* phantom = Find<QComboBox>(window, "liveCalibratePhantom");
  phantom->setCurrentIndex(phantom->findText("single-wall"));
  Find<QLineEdit>(window, "liveCalibrateRoi")->setText("225, 40, 350, 510");  // PLUS's
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Find<QPushButton>(window, "liveCalibrateButton")->isEnabled(); }, kTimeoutMs))
      << Text(window, "liveMessageLabel").toStdString();
  QTest::mouseClick(Find<QPushButton>(window, "liveCalibrateButton"), Qt::LeftButton);
  // The playback ends, the recording with it, and the run solves what it has.
  LiveCalibrationController* live = window.live_calibration_controller();
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->state() == LiveState::kStopped; }, kTimeoutMs))
      << Panel(window)->signal_text().toStdString();
  const LiveCalibrationStatus& status = live->status();
  EXPECT_GT(status.frames_with_features, 100) << status.BriefReport();
  EXPECT_FALSE(status.good_enough);
  const QString signal = Panel(window)->signal_text();
  EXPECT_FALSE(signal.contains("GOOD ENOUGH")) << signal.toStdString();
  EXPECT_TRUE(signal.contains("could not determine") || signal.contains("not yet good enough"))
      << signal.toStdString();
  EXPECT_TRUE(Panel(window)->advice_text().contains("tilt"))
      << Panel(window)->advice_text().toStdString();
  const auto* bars = Find<CoverageBarsWidget>(window, "liveCoverageBars");
  EXPECT_FALSE(bars->RowText(0).endsWith("ok")) << bars->RowText(0).toStdString();
}

// The child: live-calibrates on the session in its folder, reporting the frames recorded,
// until killed. Skipped unless the parent started it.
TEST(LiveCalibrationTest, ChildLiveCalibratesUntilKilled) {
  const char* dir = std::getenv(kChildVariable);
  if (dir == nullptr) GTEST_SKIP() << "the child of KilledMidScanOffersWhatWasKept";
  MainWindow window;
  ConnectOperator(window, std::string(dir) + "/session.json", "paper", 4,
                  std::string(dir) + "/live.igs.mha");
  QTest::mouseClick(Find<QPushButton>(window, "liveCalibrateButton"), Qt::LeftButton);
  for (;;) {
    std::printf("RECORDED %lld\n", window.live_controller()->stats().frames_recorded);
    std::fflush(stdout);
    QTest::qWait(100);
  }
}

TEST(LiveCalibrationTest, KilledMidScanOffersWhatWasKept) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_calibration_kill");
  const std::string recording = dir + "/live.igs.mha";
  QProcess child;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert(kChildVariable, QString::fromStdString(dir));
  child.setProcessEnvironment(environment);
  child.start(QCoreApplication::applicationFilePath(),
              {"--gtest_filter=LiveCalibrationTest.ChildLiveCalibratesUntilKilled"});
  ASSERT_TRUE(child.waitForStarted(30000));
  long long recorded_before_kill = 0;
  std::string pending;
  while (recorded_before_kill < kFramesBeforeKill) {
    ASSERT_TRUE(child.waitForReadyRead(kTimeoutMs))
        << "the child stopped: " << child.readAllStandardError().toStdString();
    pending += child.readAllStandardOutput().toStdString();
    for (size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
      long long frames = 0;
      if (std::sscanf(pending.c_str(), "RECORDED %lld", &frames) == 1)
        recorded_before_kill = frames;
    }
  }
  ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
  ASSERT_TRUE(child.waitForFinished(30000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  // What was kept is readable: every frame recorded before the kill, and the observations of
  // the frames segmented before it (never more than were recorded).
  const TrackedSequence recorded = ReadSequenceMetafile(recording);
  EXPECT_GE(static_cast<long long>(recorded.frames.size()), recorded_before_kill);
  const LineRecords observations = ReadLinesCsv(PathBesideSequence(recording, ".lines.csv"));
  EXPECT_GT(observations.size(), 0u);
  EXPECT_LE(observations.size(), recorded.frames.size());

  // The next window on the same session offers the calibration of what was kept.
  MainWindow window;
  window.show();
  ASSERT_NE(window.OpenSession(QString::fromStdString(dir + "/session.json"), WhenLocked::kAsk),
            SessionKeeper::Outcome::kLocked);
  EXPECT_EQ(window.current_tab(), MainWindow::Tab::kLive);
  auto* review = Find<QPushButton>(window, "liveReviewCalibrationButton");
  ASSERT_TRUE(review->isVisible());
  EXPECT_TRUE(review->text().startsWith("Calibrate what was kept: live.igs.mha"))
      << review->text().toStdString();
  EXPECT_TRUE(Text(window, "liveMessageLabel").contains("did not end"));
  QTest::mouseClick(review, Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated, kTimeoutMs))
      << window.controller()->session().last_error();
  EXPECT_EQ(window.controller()->session().frame_count(), static_cast<int>(recorded.frames.size()));
}

}  // namespace
}  // namespace uscal::ui
