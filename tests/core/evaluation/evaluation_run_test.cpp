// RunEvaluation (core/evaluation/evaluation_run.h): the function behind `uscal evaluate` and
// the studio's Evaluation tab. It gives the core measures' numbers, and exactly what the CLI
// writes on the same files.
#include "core/evaluation/evaluation_run.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/evaluation/distances_csv.h"
#include "core/evaluation/evaluated_calibration.h"
#include "core/evaluation/evaluation_histograms.h"
#include "core/evaluation/html_text.h"
#include "app/demo/studio_demo_files.h"
#include "core/io/points_csv.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

class EvaluationRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(testing::TempDir("EvaluationRunTest"));
    files_ = new EvaluationDemoFiles(WriteEvaluationDemoFiles(*dir_, 7));
  }
  static void TearDownTestSuite() {
    delete files_;
    delete dir_;
  }
  static EvaluationOptions OneCalibration(EvaluationMeasure measure, const std::string& points) {
    EvaluationOptions options;
    options.measure = measure;
    options.calibration_files = {files_->calibrations.front()};
    options.points_file = points;
    return options;
  }
  // The "evaluation" object the CLI wrote with --json.
  static nlohmann::json CliEvaluation(const std::string& arguments) {
    const testing::CliRun r = testing::RunUscal(*dir_, arguments + " --json " + *dir_ + "/cli.json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(ReadWholeFile(*dir_ + "/cli.json"));
  }
  static std::string* dir_;
  static EvaluationDemoFiles* files_;
};
std::string* EvaluationRunTest::dir_ = nullptr;
EvaluationDemoFiles* EvaluationRunTest::files_ = nullptr;

TEST_F(EvaluationRunTest, PrecisionIsTheCoreMeasureAndWhatTheCliWrites) {
  EvaluationOptions options;
  options.calibration_files = files_->calibrations;
  const EvaluationReport report = RunEvaluation(options);
  std::vector<ProbeFromImage> calibrations;
  for (const std::string& path : files_->calibrations) {
    calibrations.push_back(ReadCalibrationForEvaluation(path).probe_from_image);
  }
  const CalibrationPrecisionReport direct =
      EvaluateCalibrationPrecision(calibrations, CalibrationPrecisionOptions{});
  ASSERT_TRUE(report.tables.calibration_precision);
  EXPECT_EQ(report.tables.calibration_precision->distances_mm, direct.distances_mm);
  EXPECT_EQ(report.tables.calibration_precision->summary.count, 10);  // 5 calibrations
  ASSERT_TRUE(report.tables.calibration_difference);
  EXPECT_EQ(report.image_width, 640);  // the corner (639, 479) + 1
  // Simulated cross-wire calibrations scatter by millimetres, not by metres or zero.
  EXPECT_GT(direct.summary.mean, 0.05);
  EXPECT_LT(direct.summary.mean, 10.0);
  std::string command = "evaluate precision";
  for (const std::string& path : files_->calibrations) command += " " + path;
  const nlohmann::json cli = CliEvaluation(command);
  EXPECT_EQ(cli, nlohmann::json::parse(report.ToJson()));
  EXPECT_EQ(report.FullReport(), direct.FullReport() + report.tables.calibration_difference->FullReport());
}

TEST_F(EvaluationRunTest, PointMeasuresAreTheCoreMeasuresAndWhatTheCliWrites) {
  const ProbeFromImage calibration =
      ReadCalibrationForEvaluation(files_->calibrations.front()).probe_from_image;
  const std::string common = " --calibration " + files_->calibrations.front() + " --points ";

  const EvaluationReport reconstruction =
      RunEvaluation(OneCalibration(EvaluationMeasure::kReconstruction, files_->cross_views));
  // The points streamed from the file give what the rows held in memory give.
  const ReconstructionPrecisionReport held =
      EvaluateReconstructionPrecision(ReadPointsCsv(files_->cross_views), calibration);
  EXPECT_EQ(reconstruction.tables.reconstruction_precision->summary.ToJson(),
            held.summary.ToJson());
  EXPECT_EQ(reconstruction.tables.reconstruction_precision->histogram.ToJson(),
            held.histogram.ToJson());
  EXPECT_EQ(reconstruction.tables.reconstruction_precision->summary.count, 49 * 48 / 2);
  EXPECT_EQ(CliEvaluation("evaluate reconstruction" + common + files_->cross_views),
            nlohmann::json::parse(reconstruction.ToJson()));

  EvaluationOptions accuracy_options = OneCalibration(EvaluationMeasure::kAccuracy, files_->pin_views);
  accuracy_options.distances_file = files_->distances;
  const EvaluationReport accuracy = RunEvaluation(accuracy_options);
  EXPECT_EQ(accuracy.tables.reconstruction_accuracy->errors_mm,
            EvaluateReconstructionAccuracy(ReadPointsCsv(files_->pin_views),
                                           ReadDistancesCsv(files_->distances), calibration)
                .errors_mm);
  EXPECT_EQ(accuracy.tables.reconstruction_accuracy->summary.count, 10 * 64);
  EXPECT_EQ(CliEvaluation("evaluate accuracy" + common + files_->pin_views + " --distances " +
                          files_->distances),
            nlohmann::json::parse(accuracy.ToJson()));

  EvaluationOptions validation_options =
      OneCalibration(EvaluationMeasure::kValidation, files_->cross_views);
  validation_options.target.point_in_phantom = files_->cross_in_tracker;
  const EvaluationReport validation = RunEvaluation(validation_options);
  ASSERT_TRUE(validation.tables.validation);
  EXPECT_EQ(validation.tables.validation->points.size(), 49u);
  // One calibration from a noisy scan, a cross at a known place: errors of millimetres.
  EXPECT_LT(validation.tables.validation->error_3d.mean, 10.0);
  EXPECT_EQ(CliEvaluation("evaluate validate" + common + files_->cross_views + " --target 0,0,-20"),
            nlohmann::json::parse(validation.ToJson()));
}

TEST_F(EvaluationRunTest, CalibrationsInMemoryComeFirstAndCount) {
  EvaluationOptions options;
  CalibrationFileSummary session;
  session.source = "the current session";
  session.probe_from_image = files_->true_probe_from_image;
  options.calibrations = {session};
  options.calibration_files = {files_->calibrations[0]};
  const EvaluationReport report = RunEvaluation(options);
  ASSERT_EQ(report.calibrations.size(), 2u);
  EXPECT_EQ(report.calibrations[0].source, "the current session");
  EXPECT_EQ(report.tables.sources.front(), "the current session");
  const double expected = (files_->true_probe_from_image.PointInProbe(639, 479) -
                           ReadCalibrationForEvaluation(files_->calibrations[0])
                               .probe_from_image.PointInProbe(639, 479))
                              .norm();
  EXPECT_NEAR(report.tables.calibration_precision->distances_mm.at(0), expected, 1e-9);
}

TEST_F(EvaluationRunTest, HistogramsAreThoseOfTheReportSections) {
  EvaluationOptions options;
  options.calibration_files = files_->calibrations;
  const EvaluationReport report = RunEvaluation(options);
  const std::vector<EvaluationHistogram> histograms = EvaluationHistograms(report.tables);
  ASSERT_EQ(histograms.size(), 2u);  // precision, then operator variability
  EXPECT_EQ(histograms[0].histogram.total(), 10);
  EXPECT_EQ(histograms[1].marker, report.tables.calibration_difference->summary.median);
  const std::string html = report.ToHtml("2026-01-01");
  for (const EvaluationHistogram& h : histograms) {
    EXPECT_NE(html.find(HtmlEscape(h.caption)), std::string::npos) << h.caption;
  }
}

TEST_F(EvaluationRunTest, BadInputIsOneLineNamingWhat) {
  EvaluationOptions options;
  options.calibration_files = {files_->calibrations[0]};
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("at least two"), std::string::npos) << why;
  EXPECT_THROW(RunEvaluation(options), InputError);

  options = OneCalibration(EvaluationMeasure::kAccuracy, files_->pin_views);
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("distances"), std::string::npos) << why;

  options = OneCalibration(EvaluationMeasure::kReconstruction, files_->cross_views);
  options.image_width = 1;
  options.image_height = 480;
  EXPECT_FALSE(options.IsValid(&why));

  WriteFileAtomically(*dir_ + "/broken.xml", "<precomputed_transform><description>x");
  options = OneCalibration(EvaluationMeasure::kReconstruction, files_->cross_views);
  options.calibration_files = {*dir_ + "/broken.xml"};
  try {
    RunEvaluation(options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.xml"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  // A validation error names the points file whose rows caused it.
  options = OneCalibration(EvaluationMeasure::kValidation, files_->cross_views);
  try {
    RunEvaluation(options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(files_->cross_views + ": ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace uscal
