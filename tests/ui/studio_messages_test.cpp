// Messages that follow the state (issue 18): the banner is cleared by a change of phantom,
// Results says the next action for the phantom and state (and hides an empty chart), the
// progress bars are cleared when their job ends, the frame's label follows a hand
// rejection, infinite condition numbers say which parameters make them so, and an edit
// after calibrating keeps the calibration shown, greyed and marked stale.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <cmath>

#include "tests/ui/gui_test_support.h"
#include "ui/annotation_workspace.h"
#include "ui/frame_browser_widget.h"
#include "ui/job_progress_bar.h"
#include "ui/results_panel.h"
#include "ui/residual_chart_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

QString ResultsText(MainWindow& window) { return Find<QLabel>(window, "resultsSummary")->text(); }

TEST(StudioMessagesTest, BannerIsClearedByAChangeOfPhantom) {
  MainWindow window;
  window.show();
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  // A refused request (calibrating before detecting) is shown...
  window.controller()->session().calibration().RequestCalibrate();
  ASSERT_FALSE(window.banner_text().isEmpty());
  // ... and is no longer true once the phantom changed.
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kSingleWall)));
  EXPECT_TRUE(window.banner_text().isEmpty()) << window.banner_text().toStdString();
}

TEST(StudioMessagesTest, PlaneResultsProgressLabelsAndConditionNumbers) {
  MainWindow window;
  window.show();
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  EXPECT_NE(ResultsText(window).indexOf("detect the lines"), -1) << ResultsText(window).toStdString();
  EXPECT_NE(ResultsText(window).indexOf("Calibrate (step 3)"), -1);
  EXPECT_FALSE(Find<ResidualChartWidget>(window, "residualChart")->isVisible())
      << "an empty chart says nothing";
  QTest::mouseClick(Find<QPushButton>(window, "detectAllButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady));
  auto* detection = Find<JobProgressBar>(window, "detectionProgress");
  EXPECT_FALSE(detection->running());
  EXPECT_EQ(detection->format(), "idle") << "the finished job's count is gone";
  EXPECT_EQ(detection->value(), detection->minimum() - 1) << "reset";

  // A frame the detector accepted, rejected by hand: its label says so.
  const CalibrationSessionComponent& session = window.controller()->session();
  int frame = 0;
  while (frame < session.frame_count() && !session.document().lines[frame].accepted) ++frame;
  ASSERT_LT(frame, session.frame_count());
  Find<FrameBrowserWidget>(window, "frameBrowser")->SetCurrentFrame(frame);
  ASSERT_TRUE(window.controller()->session().plane().RequestToggleFrame(frame));
  const QString verdict = Find<QLabel>(window, "previewVerdict")->text();
  EXPECT_NE(verdict.indexOf("rejected by hand"), -1) << verdict.toStdString();
  ASSERT_TRUE(window.controller()->session().plane().RequestToggleFrame(frame));

  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated));
  auto* calibration = Find<JobProgressBar>(window, "calibrationProgress");
  EXPECT_FALSE(calibration->running());
  EXPECT_EQ(calibration->format(), "idle");
  const CalibrationReport& report = *session.calibration().report();
  if (!std::isfinite(report.condition_numbers.all)) {
    EXPECT_NE(ResultsText(window).indexOf("infinite by design"), -1)
        << ResultsText(window).toStdString();
    EXPECT_NE(ResultsText(window).indexOf("phantom"), -1) << "names the parameters";
  }
  EXPECT_TRUE(Find<ResidualChartWidget>(window, "residualChart")->isVisible());
}

TEST(StudioMessagesTest, CrossWireResultsSayAnnotateAndAnEditMarksTheCalibrationStale) {
  MainWindow window;
  window.show();
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kCrossWire)));
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  EXPECT_NE(ResultsText(window).indexOf("annotate the targets (step 2)"), -1)
      << ResultsText(window).toStdString();
  EXPECT_EQ(ResultsText(window).indexOf("detect the lines"), -1);
  CalibrationSessionComponent& session = window.controller()->session();
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    const FeatureTruth& truth = session.truth()->features[frame];
    if (!truth.points.empty()) {
      session.points().RequestAnnotate(frame, truth.points[0].x(), truth.points[0].y(), "");
    }
  }
  ASSERT_TRUE(session.Accepts(SessionInput::kRequestCalibrate));
  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated)) << session.last_error();
  const QString calibrated = ResultsText(window);
  EXPECT_NE(calibrated.indexOf("RMS residual"), -1);

  // One stray click after calibrating: the calibration stays shown, greyed, "stale".
  auto* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  workspace->SetCurrentFrame(1);
  QTest::mouseClick(workspace->view(), Qt::LeftButton, Qt::NoModifier,
                    testing::WidgetPoint(workspace->view(), 200, 150));
  ASSERT_NE(session.state(), SessionState::kCalibrated);
  auto* results = Find<ResultsPanel>(window, "resultsPanel");
  EXPECT_TRUE(results->showing_stale());
  EXPECT_NE(ResultsText(window).indexOf("Stale"), -1) << ResultsText(window).toStdString();
  EXPECT_NE(ResultsText(window).indexOf("RMS residual"), -1) << "the old result is still shown";
  EXPECT_NE(window.banner_text().indexOf("stale"), -1) << window.banner_text().toStdString();
  // Recalibrating replaces it.
  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated)) << session.last_error();
  EXPECT_FALSE(results->showing_stale());
  EXPECT_EQ(ResultsText(window).indexOf("Stale"), -1);
}

}  // namespace
}  // namespace uscal::ui
