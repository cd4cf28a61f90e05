#include "core/evaluation/html_report.h"

#include <gtest/gtest.h>

#include "core/evaluation/html_text.h"
#include "core/evaluation/svg_plot.h"
#include "tests/core/evaluation/evaluation_test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;
using testing::LabelledView;
using testing::View;

size_t Occurrences(const std::string& text, const std::string& what) {
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(HtmlTextTest, EscapesMarkup) {
  EXPECT_EQ(HtmlEscape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
}

TEST(HtmlTextTest, FormatTextGrowsAsNeeded) {
  const std::string long_text(600, 'x');
  EXPECT_EQ(FormatText("%s!", long_text.c_str()).size(), 601u);
  EXPECT_EQ(FormatText("%.2f mm", 1.005), "1.00 mm");
}

TEST(SvgPlotTest, NiceTicksCoverTheRangeInOneTwoFiveSteps) {
  const std::vector<double> ticks = NiceTicks(0, 7.3);
  ASSERT_EQ(ticks.size(), 5u);  // 0 2 4 6 8
  EXPECT_DOUBLE_EQ(ticks.front(), 0);
  EXPECT_DOUBLE_EQ(ticks[1], 2);
  EXPECT_DOUBLE_EQ(ticks.back(), 8);
  const std::vector<double> small = NiceTicks(-0.013, 0.021);
  EXPECT_LE(small.front(), -0.013);
  EXPECT_GE(small.back(), 0.021);
  EXPECT_NEAR(small[1] - small[0], 0.01, 1e-12);
}

CalibrationReport HandMadeReport() {
  CalibrationReport r;
  r.method = "cross-wire";
  r.equations = CalibrationMethod::kPointTarget;
  r.probe_from_image = AxisAlignedCalibration(0.0834, 0.0831, {12.5, -3.25, 90.0});
  r.canonical = r.probe_from_image.Parameters();
  r.parameter_std.sx = 0.0004;
  r.rms_mm = 0.56;
  r.num_equations = 153;
  for (int i = 0; i < 51; ++i) {
    r.residuals.push_back({i, 0.3 + 0.01 * i, i != 7});
    r.inlier_mask.push_back(i != 7);
  }
  r.iterations = 9;
  r.condition_numbers = {6.9e18, 4867, 87.5};
  r.frames_used = 51;
  r.frames_rejected = 2;
  r.corner = {639, 479};
  r.corner_precision_mm = 0.41;
  r.warnings = {"frame 7 <rejected> as an outlier"};
  return r;
}

HtmlReportOptions FixedDate() {
  HtmlReportOptions options;
  options.date = "2024-05-01 10:00";
  return options;
}

void ExpectSelfContained(const std::string& html) {
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Occurrences(html, "<script"), 0u);
  EXPECT_EQ(Occurrences(html, "<link"), 0u);
  EXPECT_EQ(Occurrences(html, "src="), 0u);
  EXPECT_EQ(Occurrences(html, "url("), 0u);
  // The only URL is the SVG namespace name, which nothing fetches.
  EXPECT_EQ(Occurrences(html, "http"), Occurrences(html, "xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_EQ(Occurrences(html, "<section>"), Occurrences(html, "</section>"));
  EXPECT_EQ(Occurrences(html, "<svg"), Occurrences(html, "</svg>"));
  EXPECT_EQ(Occurrences(html, "<table"), Occurrences(html, "</table>"));
  EXPECT_NE(html.find("@media print"), std::string::npos);
}

TEST(HtmlReportTest, CalibrationReportHasEverySectionTheIssueAsksFor) {
  const std::string html = RenderCalibrationReportHtml(HandMadeReport(), nullptr, FixedDate());
  ExpectSelfContained(html);
  EXPECT_NE(html.find("2024-05-01 10:00"), std::string::npos);                   // date
  EXPECT_NE(html.find("cross-wire (point-target equations)"), std::string::npos);  // method
  EXPECT_NE(html.find("51 frames used, 2 rejected"), std::string::npos);          // data
  EXPECT_NE(html.find("0.083400"), std::string::npos);                            // sx
  EXPECT_NE(html.find("0.000400"), std::string::npos);                            // its std
  EXPECT_NE(html.find("Image pixel (u, v, 0, 1) &rarr; Probe (mm)"), std::string::npos);
  EXPECT_NE(html.find("90.000000"), std::string::npos);                           // matrix t_z
  EXPECT_NE(html.find("0.560 mm"), std::string::npos);                            // RMS
  EXPECT_NE(html.find("<b>87.5</b>"), std::string::npos);                         // scaled kappa
  EXPECT_NE(html.find("frame 7 &lt;rejected&gt; as an outlier"), std::string::npos);
  EXPECT_NE(html.find("Residual histogram"), std::string::npos);
  EXPECT_NE(html.find("Residual per frame"), std::string::npos);
  EXPECT_EQ(Occurrences(html, "stroke=\"#b03a2e\" stroke-width=\"1.5\"/>"), 1u);  // one outlier
  EXPECT_NE(html.find("Sign-off"), std::string::npos);
  EXPECT_EQ(html.find("Calibration precision"), std::string::npos);  // no tables given
}

TEST(HtmlReportTest, EvaluationTablesAreAppended) {
  EvaluationTables tables;
  tables.sources = {"views.csv"};
  tables.calibration_precision = EvaluateCalibrationPrecision(
      {AxisAlignedCalibration(0.1, 0.1), AxisAlignedCalibration(0.11, 0.1)}, {});
  tables.reconstruction_precision = EvaluateReconstructionPrecision(
      {View(0, 0), View(3, 4), View(0, 0, {0, 0, 12}), View(1, 1), View(2, 0)},
      AxisAlignedCalibration(1, 1));
  tables.reconstruction_accuracy = EvaluateReconstructionAccuracy(
      {LabelledView(0, 0, "a"), LabelledView(101, 0, "b")}, {{"a", "b", 100, ""}},
      AxisAlignedCalibration(1, 1));
  ValidationTarget target;
  target.point_in_phantom = Eigen::Vector3d(10, 20, 0);
  tables.validation = ValidateCalibration({View(13, 24), View(10, 21)},
                                          AxisAlignedCalibration(1, 1), target, {});
  CalibrationDifferenceOptions small;
  small.width = 64;
  small.height = 48;
  tables.calibration_difference = EvaluateCalibrationDifference(
      {AxisAlignedCalibration(0.1, 0.1), AxisAlignedCalibration(0.11, 0.1)}, small);
  tables.calibration_residuals = tables.validation;
  const std::string html = RenderCalibrationReportHtml(HandMadeReport(), &tables, FixedDate());
  ExpectSelfContained(html);
  for (const char* title :
       {"Calibration precision (Prager et al. 1998, Table 4)",
        "Reconstruction precision (Prager et al. 1998, Table 5",
        "Reconstruction accuracy (Prager et al. 1998, Table 6)", "Validation on an independent set",
        "Calibration difference (Yaniv et al. 2011)", "not an independent validation", "views.csv",
        // The references in full at the end.
        "<h2>References</h2>", "Rapid calibration for 3-D freehand ultrasound",
        "Ultrasound in Medicine and Biology 20(9):923-936, 1994"}) {
    EXPECT_NE(html.find(title), std::string::npos) << title;
  }
  EXPECT_NE(html.find("<td>6.39</td>"), std::string::npos);  // Table 4 mean: 639 * 0.01
}

TEST(HtmlReportTest, EvaluationPageShowsTheFileCalibrations) {
  CalibrationFileSummary file;
  file.source = "cal<1>.xml";
  file.description = "cross-wire, operator A";
  file.computation_date = "2011 Jan 16 15:47:28";
  file.estimation_error_mm = 0.4281934697;
  file.probe_from_image = AxisAlignedCalibration(0.1, 0.1, {1, 2, 3});
  EvaluationTables tables;
  tables.calibration_precision = EvaluateCalibrationPrecision(
      {file.probe_from_image, AxisAlignedCalibration(0.1, 0.1)}, {});
  HtmlReportOptions options = FixedDate();
  options.title = "Calibration precision";
  const std::string html = RenderEvaluationReportHtml({file}, tables, options);
  ExpectSelfContained(html);
  EXPECT_NE(html.find("cal&lt;1&gt;.xml"), std::string::npos);
  EXPECT_NE(html.find("0.428 mm"), std::string::npos);
  EXPECT_NE(html.find("unknown"), std::string::npos);  // no uncertainty in an XML file
}

}  // namespace
}  // namespace uscal
