// EvaluationComponent: the studio's evaluations give RunEvaluation's numbers (the CLI's, see
// tests/core/evaluation/evaluation_run_test.cpp) and export the HTML report atomically.
#include "core/session/evaluation_component.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/demo/studio_demo_files.h"
#include "core/util/atomic_file.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

class EvaluationComponentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    files_ = WriteEvaluationDemoFiles(dir_, 11, 3);
  }
  std::string dir_;
  EvaluationDemoFiles files_;
};

TEST_F(EvaluationComponentTest, EachMeasureGivesRunEvaluationsNumbers) {
  InlineJobRunner runner;
  EvaluationComponent component(&runner);
  std::vector<EvaluationOptions> runs(4);
  runs[0].calibration_files = files_.calibrations;
  runs[1].measure = EvaluationMeasure::kReconstruction;
  runs[1].points_file = files_.cross_views;
  runs[2].measure = EvaluationMeasure::kAccuracy;
  runs[2].points_file = files_.pin_views;
  runs[2].distances_file = files_.distances;
  runs[3].measure = EvaluationMeasure::kValidation;
  runs[3].points_file = files_.cross_views;
  runs[3].target.point_in_phantom = files_.cross_in_tracker;
  for (size_t i = 1; i < runs.size(); ++i) runs[i].calibration_files = {files_.calibrations[1]};
  for (const EvaluationOptions& options : runs) {
    ASSERT_TRUE(component.RequestEvaluate(options));
    ASSERT_EQ(component.job().state(), JobState::kSucceeded) << component.job().last_error();
    EXPECT_EQ(component.report()->ToJson(), RunEvaluation(options).ToJson())
        << EvaluationMeasureName(options.measure);
    EXPECT_EQ(component.report()->title, EvaluationMeasureTitle(options.measure));
  }
}

TEST_F(EvaluationComponentTest, ExportsTheHtmlReportWithItsTables) {
  InlineJobRunner runner;
  EvaluationComponent component(&runner);
  std::vector<std::string> errors;
  ReportJob<EvaluationReport>::Observers observers;
  observers.error = [&](const std::string& message) { errors.push_back(message); };
  component.job().SetObservers(observers);
  // Nothing to export before an evaluation: refused in words, no file.
  EXPECT_FALSE(component.RequestExportHtml(dir_ + "/early.html"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("run an evaluation first"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/early.html"));

  EvaluationOptions options;
  options.calibration_files = files_.calibrations;
  ASSERT_TRUE(component.RequestEvaluate(options));
  ASSERT_TRUE(component.RequestExportHtml(dir_ + "/report.html", "2026-12-14"));
  const std::string html = ReadWholeFile(dir_ + "/report.html");
  EXPECT_EQ(html, component.report()->ToHtml("2026-12-14"));
  EXPECT_NE(html.find("<table"), std::string::npos);
  EXPECT_NE(html.find("Calibration precision"), std::string::npos);
  EXPECT_EQ(component.exported_path(), dir_ + "/report.html");
  // An unwritable place: one line, nothing written.
  EXPECT_FALSE(component.RequestExportHtml(dir_ + "/no/such/folder/report.html"));
  EXPECT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[1].find('\n'), std::string::npos) << errors[1];
}

TEST_F(EvaluationComponentTest, AMalformedCalibrationFailsTheJobWithOneLine) {
  WriteFileAtomically(dir_ + "/broken.xml", "<precomputed_transform>\n<transformation>1 2");
  testing::SteppedJobRunner runner;
  EvaluationComponent component(&runner);
  EvaluationOptions options;
  options.calibration_files = {files_.calibrations[0], dir_ + "/broken.xml"};
  ASSERT_TRUE(component.RequestEvaluate(options));
  EXPECT_TRUE(component.job().busy());
  EXPECT_FALSE(component.RequestEvaluate(options));  // one at a time
  EXPECT_FALSE(component.RequestExportHtml(dir_ + "/busy.html"));
  runner.Finish();
  EXPECT_EQ(component.job().state(), JobState::kFailed);
  EXPECT_FALSE(component.report());
  const std::string& error = component.job().last_error();
  EXPECT_NE(error.find("broken.xml"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

}  // namespace
}  // namespace uscal
