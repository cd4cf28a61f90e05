// The Pivot and Evaluation tabs driven through their widgets: pivot calibration of a
// simulated stylus recording handed to the pointer method, each evaluation measure run off
// the GUI thread with the core's numbers, the HTML report exported, the session's own
// calibration evaluated, and bad files shown in one line without a crash.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <filesystem>

#include "app/demo/studio_demo_files.h"
#include "core/io/tool_poses.h"
#include "core/simulation/demo_scans.h"
#include "core/util/atomic_file.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/evaluation_panel.h"
#include "ui/pivot_panel.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

bool WaitForJob(const BatchJobComponent& job, JobState state, int timeout_ms = 120000) {
  return QTest::qWaitFor([&] { return job.state() == state; }, timeout_ms);
}

class PivotEvaluationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::uscal::testing::TempDir(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    window_.controller()->session().SetAutosavePath(dir_ + "/session.json");
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
  }
  EvaluationComponent& evaluation() { return window_.evaluation_controller()->evaluation(); }
  // Clicks Evaluate and waits for the outcome.
  void ClickEvaluate(JobState expected) {
    QTest::mouseClick(Find<QPushButton>(window_, "evaluateButton"), Qt::LeftButton);
    ASSERT_TRUE(WaitForJob(evaluation().job().job(), expected)) << evaluation().job().last_error();
  }
  std::string dir_;
  MainWindow window_;
};

TEST_F(PivotEvaluationTest, PivotOnARecordingShowsTheTipAndFeedsThePointer) {
  const std::string path = dir_ + "/stylus.igs.mha";
  const SimulationTruth truth = WritePivotDemoSequence(path, 5);
  window_.ShowTab(MainWindow::Tab::kPivot);
  auto* use_tip = Find<QPushButton>(window_, "useTipButton");
  EXPECT_FALSE(use_tip->isEnabled());  // no tip yet
  auto* field = Find<QLineEdit>(window_, "pivotPath");
  field->clear();
  QTest::keyClicks(field, QString::fromStdString(path));
  QTest::mouseClick(Find<QPushButton>(window_, "pivotRunButton"), Qt::LeftButton);
  const PivotCalibrationComponent& pivot = window_.evaluation_controller()->pivot();
  ASSERT_TRUE(WaitForJob(pivot.job().job(), JobState::kSucceeded)) << pivot.job().last_error();
  QTest::qWait(20);
  // The core's answer on the same file, shown in the table with the frames named.
  const PivotReport direct = CalibratePivot(ReadToolPoses(path, "Stylus"), PivotOptions{}, path);
  ASSERT_TRUE(pivot.report());
  EXPECT_EQ(pivot.report()->tip_in_tool, direct.tip_in_tool);
  auto* axes = Find<QTableWidget>(window_, "pivotAxes");
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(axes->item(r, 0)->text(), QString::number(direct.tip_in_tool(r), 'f', 2));
    EXPECT_EQ(axes->item(r, 2)->text(), QString::number(direct.standard_deviation_mm(r), 'f', 2));
  }
  EXPECT_LT((direct.tip_in_tool - truth.tip_in_stylus).norm(), direct.rms_uncertainty_mm);
  EXPECT_NE(Find<QLabel>(window_, "pivotSummary")->text().indexOf(
                QString("RMS %1 mm").arg(direct.rms_mm, 0, 'f', 2)),
            -1);
  // "Use for pointer calibration": the session's pointer method gets the tip.
  ASSERT_TRUE(use_tip->isEnabled());
  QTest::mouseClick(use_tip, Qt::LeftButton);
  ASSERT_TRUE(window_.controller()->session().document().tip_in_stylus);
  EXPECT_EQ(*window_.controller()->session().document().tip_in_stylus, direct.tip_in_tool);
}

TEST_F(PivotEvaluationTest, APivotFileThatIsNotARecordingIsOneLineInThePanel) {
  const std::string path = dir_ + "/not_a_recording.igs.mha";
  WriteFileAtomically(path, "ObjectType = Image\nNDims = banana\n");
  Find<PivotPanel>(window_, "pivotPanel")->CalibrateFile(QString::fromStdString(path));
  const PivotCalibrationComponent& pivot = window_.evaluation_controller()->pivot();
  ASSERT_TRUE(WaitForJob(pivot.job().job(), JobState::kFailed));
  QTest::qWait(20);
  const QString shown = Find<QLabel>(window_, "pivotError")->text();
  EXPECT_NE(shown.indexOf("not_a_recording.igs.mha"), -1) << shown.toStdString();
  EXPECT_EQ(shown.indexOf('\n'), -1) << shown.toStdString();
  EXPECT_FALSE(Find<QPushButton>(window_, "useTipButton")->isEnabled());
  EXPECT_TRUE(Find<QPushButton>(window_, "pivotRunButton")->isEnabled());
}

TEST_F(PivotEvaluationTest, EachMeasureGivesTheCoresNumbersAndTheReportExports) {
  const EvaluationDemoFiles files = WriteEvaluationDemoFiles(dir_, 3, 4);
  window_.ShowTab(MainWindow::Tab::kEvaluation);
  EvaluationPanel* panel = Find<EvaluationPanel>(window_, "evaluationPanel");
  auto* export_button = Find<QPushButton>(window_, "exportHtmlButton");
  EXPECT_FALSE(export_button->isEnabled());
  QStringList calibrations;
  for (const std::string& path : files.calibrations) calibrations << QString::fromStdString(path);

  // Calibration precision and operator variability over the four calibrations.
  panel->SetMeasure(EvaluationMeasure::kPrecision);
  panel->SetCalibrationFiles(calibrations);
  ClickEvaluate(JobState::kSucceeded);
  QTest::qWait(20);
  EXPECT_EQ(evaluation().report()->ToJson(), RunEvaluation(panel->Options()).ToJson());
  EXPECT_EQ(evaluation().report()->tables.calibration_precision->summary.count, 6);
  EXPECT_EQ(Find<QTableWidget>(window_, "evaluationTable")->rowCount(), 2);
  EXPECT_EQ(panel->histogram_count(), 2);
  EXPECT_TRUE(export_button->isEnabled());
  const QString html_path = QString::fromStdString(dir_ + "/precision.html");
  ASSERT_TRUE(panel->ExportHtml(html_path));
  const std::string html = ReadWholeFile(html_path.toStdString());
  EXPECT_NE(html.find("<table"), std::string::npos);
  EXPECT_NE(html.find("Calibration precision"), std::string::npos);
  EXPECT_NE(html.find("calibration_4.xml"), std::string::npos);

  // The point measures with one calibration, the points typed into their field.
  panel->SetCalibrationFiles({calibrations.front()});
  panel->SetMeasure(EvaluationMeasure::kReconstruction);
  auto* points = Find<QLineEdit>(window_, "evaluationPoints");
  ASSERT_TRUE(points->isVisible());
  QTest::keyClicks(points, QString::fromStdString(files.cross_views));
  ClickEvaluate(JobState::kSucceeded);
  QTest::qWait(20);
  EXPECT_EQ(evaluation().report()->tables.reconstruction_precision->summary.count, 49 * 48 / 2);
  EXPECT_EQ(evaluation().report()->ToJson(), RunEvaluation(panel->Options()).ToJson());
  EXPECT_EQ(panel->histogram_count(), 1);

  panel->SetMeasure(EvaluationMeasure::kAccuracy);
  panel->SetPointsFile(QString::fromStdString(files.pin_views));
  panel->SetDistancesFile(QString::fromStdString(files.distances));
  ClickEvaluate(JobState::kSucceeded);
  QTest::qWait(20);
  EXPECT_EQ(evaluation().report()->tables.reconstruction_accuracy->summary.count, 10 * 64);
  EXPECT_EQ(evaluation().report()->ToJson(), RunEvaluation(panel->Options()).ToJson());

  panel->SetMeasure(EvaluationMeasure::kValidation);
  panel->SetPointsFile(QString::fromStdString(files.cross_views));
  panel->SetValidationPoint(files.cross_in_tracker);
  ClickEvaluate(JobState::kSucceeded);
  QTest::qWait(20);
  EXPECT_EQ(evaluation().report()->tables.validation->points.size(), 49u);
  EXPECT_EQ(evaluation().report()->ToJson(), RunEvaluation(panel->Options()).ToJson());
  EXPECT_EQ(Find<QTableWidget>(window_, "evaluationTable")->rowCount(), 2);  // 3-D, in-plane
  const QString validation_html = QString::fromStdString(dir_ + "/validation.html");
  ASSERT_TRUE(panel->ExportHtml(validation_html));
  EXPECT_NE(ReadWholeFile(validation_html.toStdString()).find("Validation on an independent set"),
            std::string::npos);
}

TEST_F(PivotEvaluationTest, AMalformedCalibrationIsOneLineAndNoCrash) {
  const EvaluationDemoFiles files = WriteEvaluationDemoFiles(dir_, 4, 2);
  const std::string broken = dir_ + "/broken.xml";
  WriteFileAtomically(broken, "<precomputed_transform><transformation>1 2 three</transformation>");
  EvaluationPanel* panel = Find<EvaluationPanel>(window_, "evaluationPanel");
  panel->SetCalibrationFiles({QString::fromStdString(files.calibrations[0]),
                              QString::fromStdString(broken)});
  ClickEvaluate(JobState::kFailed);
  QTest::qWait(20);
  const QString shown = Find<QLabel>(window_, "evaluationError")->text();
  EXPECT_NE(shown.indexOf("broken.xml"), -1) << shown.toStdString();
  EXPECT_EQ(shown.indexOf('\n'), -1) << shown.toStdString();
  EXPECT_FALSE(Find<QPushButton>(window_, "exportHtmlButton")->isEnabled());
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/evaluation_report.html"));
  // Too few calibrations: refused before any work, in words.
  panel->SetCalibrationFiles({QString::fromStdString(files.calibrations[0])});
  EXPECT_FALSE(panel->Evaluate());
  EXPECT_NE(Find<QLabel>(window_, "evaluationError")->text().indexOf("at least two"), -1);
  // The window is still usable: a good run after the failures.
  panel->SetCalibrationFiles({QString::fromStdString(files.calibrations[0]),
                              QString::fromStdString(files.calibrations[1])});
  ClickEvaluate(JobState::kSucceeded);
}

TEST_F(PivotEvaluationTest, TheSessionsCalibrationIsOneOfTheEvaluated) {
  CalibrationSessionComponent& session = window_.controller()->session();
  session.RequestLoadSimulated(DemoOptions(Phantom::kCambridge));
  ASSERT_TRUE(WaitForState(window_, SessionState::kFramesLoaded));
  session.plane().RequestDetectLines();
  ASSERT_TRUE(WaitForState(window_, SessionState::kFeaturesReady));
  session.calibration().RequestCalibrate();
  ASSERT_TRUE(WaitForState(window_, SessionState::kCalibrated)) << session.last_error();
  const EvaluationDemoFiles files = WriteEvaluationDemoFiles(dir_, 5, 2);
  EvaluationPanel* panel = Find<EvaluationPanel>(window_, "evaluationPanel");
  auto* include = Find<QCheckBox>(window_, "includeSessionCalibration");
  ASSERT_TRUE(include->isEnabled());
  QTest::mouseClick(include, Qt::LeftButton);
  ASSERT_TRUE(include->isChecked());
  panel->SetCalibrationFiles({QString::fromStdString(files.calibrations[0])});
  ClickEvaluate(JobState::kSucceeded);
  const EvaluationReport& report = *evaluation().report();
  ASSERT_EQ(report.calibrations.size(), 2u);
  EXPECT_EQ(report.calibrations[0].source, "the current session");
  EXPECT_TRUE(report.calibrations[0].probe_from_image.Matrix4().isApprox(
      session.document().result->probe_from_image, 1e-9));
}

}  // namespace
}  // namespace uscal::ui
