// Annotating a simulated cross-wire scan through the window (issue 8): synthetic mouse
// clicks at the true centres plus seeded noise, undo and redo with the keys, skips, Enter
// on suggestions, the running calibration and its residual list, then calibrate and export
// the points CSV; `uscal calibrate --points` on that CSV must give the GUI's matrix.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QPushButton>
#include <algorithm>
#include <random>

#include "core/io/igstk_xml.h"
#include "core/session/session_file.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/annotation_panel.h"
#include "ui/annotation_workspace.h"
#include "ui/residual_list_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;
using testing::WidgetPoint;
using testing::RunUscal;

// Loads the simulated cross-wire demo scan through step 1 and waits for its suggestions.
void LoadCrossWire(MainWindow& window) {
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findText("cross-wire"));
  QTest::mouseClick(Find<QPushButton>(window, "simulateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  const CalibrationSessionComponent& session = window.controller()->session();
  ASSERT_TRUE(QTest::qWaitFor([&] { return session.points().suggested_frame_count() == session.frame_count(); }, 60000));
}

TEST(AnnotationWorkflowTest, ClicksUndoSkipSuggestionsCalibrateAndMatchTheCli) {
  const std::string dir = ::uscal::testing::TempDir("gui_annotation_workflow");
  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  LoadCrossWire(window);
  const CalibrationSessionComponent& session = window.controller()->session();
  AnnotationWorkspace* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  AnnotationView* view = workspace->view();
  ASSERT_TRUE(view->isVisible()) << "a point-target phantom shows the annotation view";
  EXPECT_FALSE(Find<ImageView>(window, "imageView")->isVisible());

  std::mt19937_64 random(11);
  std::normal_distribution<double> noise(0, 0.5);
  int clicks = 0, accepted = 0, skipped = 0;
  bool undone_and_redone = false;
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    workspace->SetCurrentFrame(frame);
    const FeatureTruth& truth = session.truth()->features[frame];
    if (truth.points.empty() || frame % 9 == 4) {
      QTest::keyClick(view, Qt::Key_S);  // skip: nothing to click, or some left out
      EXPECT_EQ(StatusOf(session.document().annotations, frame), FrameStatus::kSkipped);
      ++skipped;
      continue;
    }
    if (frame % 5 == 2 && session.points().Suggestion(frame)) {
      QTest::keyClick(view, Qt::Key_Return);  // accept the suggestion and go on
      const AnnotatedPoint& point = session.document().annotations.at(frame).points.at(0);
      EXPECT_TRUE(point.from_suggestion);
      EXPECT_EQ(point.u, session.points().Suggestion(frame)->u);
      EXPECT_EQ(workspace->current_frame(), std::min(frame + 1, session.frame_count() - 1));
      ++accepted;
      continue;
    }
    const QPoint at = WidgetPoint(view, truth.points[0].x() + noise(random), truth.points[0].y() + noise(random));
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
    // The click's own sub-pixel position, not rounded to pixels.
    const AnnotatedPoint& point = session.document().annotations.at(frame).points.at(0);
    const Eigen::Vector2d expected = view->WidgetToImage(at);
    EXPECT_EQ(point.u, expected.x());
    EXPECT_EQ(point.v, expected.y());
    EXPECT_LT(std::hypot(point.u - truth.points[0].x(), point.v - truth.points[0].y()), 4.0);
    ++clicks;
    if (!undone_and_redone && clicks == 6) {
      QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
      EXPECT_EQ(StatusOf(session.document().annotations, frame), FrameStatus::kLeft);
      QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
      EXPECT_EQ(session.document().annotations.at(frame).points.at(0).u, expected.x());
      QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
      QTest::keyClick(view, Qt::Key_Y, Qt::ControlModifier);
      EXPECT_EQ(session.document().annotations.at(frame).points.at(0).v, expected.y());
      undone_and_redone = true;
    }
  }
  EXPECT_GE(clicks, 20);
  EXPECT_GE(accepted, 3);
  EXPECT_GE(skipped, 3);
  EXPECT_EQ(session.points().Progress().annotated, clicks + accepted);
  EXPECT_EQ(session.points().Progress().skipped, skipped);
  EXPECT_EQ(Find<QLabel>(window, "annotationProgress")->text().toStdString(), session.points().Progress().Text());

  // The running calibration (in the background) lists every point's residual.
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return !session.points().running_calibration_busy() && session.points().running_calibration().report.has_value() &&
           static_cast<int>(session.points().running_calibration().residuals.size()) == session.points().Progress().points;
  }, 60000)) << session.points().running_calibration().status;
  ResidualListWidget* residuals = Find<ResidualListWidget>(window, "residualList");
  EXPECT_EQ(residuals->table()->rowCount(), session.points().Progress().points);
  // "Worst" goes to the frame with the largest residual.
  window.ShowTab(MainWindow::Tab::kFrames);
  QTest::mouseClick(Find<QPushButton>(window, "worstResidualButton"), Qt::LeftButton);
  EXPECT_EQ(workspace->current_frame(), residuals->WorstFrame());
  // The timeline jumps to the frame clicked.
  workspace->SetCurrentFrame(0);
  QTest::mouseClick(workspace->strip(), Qt::LeftButton, Qt::NoModifier, workspace->strip()->CellCentre(7));
  EXPECT_EQ(workspace->current_frame(), 7);

  // Calibrate (in the background), export the points, and the same through the CLI.
  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated)) << session.last_error();
  const QString csv = QString::fromStdString(dir + "/points.csv");
  ASSERT_TRUE(Find<AnnotationPanel>(window, "annotationPanel")->ExportPointsTo(csv)) << session.last_error();
  const QString cli_xml = QString::fromStdString(dir + "/cli_probe_from_image.xml");
  RunUscal({"calibrate", "--phantom", "cross-wire", "--points", csv, "--out", cli_xml});
  const PrecomputedTransform cli = ReadPrecomputedTransformXml(cli_xml.toStdString());
  EXPECT_MATRIX_NEAR(session.calibration().report()->probe_from_image.Affine(), cli.affine, 1e-9);
  EXPECT_NEAR(session.calibration().report()->rms_mm, cli.estimation_error, 1e-9);
  // Every click is in the autosaved session (written in the background, newest state last).
  EXPECT_TRUE(QTest::qWaitFor(
      [&] {
        return ReadSessionFile(dir + "/session.json").annotations == session.document().annotations;
      },
      10000));
}

}  // namespace
}  // namespace uscal::ui
