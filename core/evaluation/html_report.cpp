#include "core/evaluation/html_report.h"

#include "core/evaluation/evaluation_sections.h"
#include "core/evaluation/html_text.h"
#include "core/evaluation/references.h"
#include "core/evaluation/svg_plot.h"
#include "core/geometry/fixed_angles.h"

namespace uscal {
namespace {

std::string MetaTable(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::string html = "<table class=\"meta\"><tbody>";
  for (const auto& [key, value] : rows) {
    html += "<tr><td><b>" + HtmlEscape(key) + "</b></td><td>" + value + "</td></tr>";
  }
  return html + "</tbody></table>\n";
}

// `std_dev` is nullptr when the uncertainty is unknown (a calibration read from a file).
std::string ParametersTable(const CalibrationParameters& p, const CalibrationParameters* std_dev) {
  HtmlTable table({"Parameter", "Value", "&plusmn; 1 std. dev.", "Unit"});
  const auto row = [&table, std_dev](const char* name, double value,
                                     double CalibrationParameters::*member, const char* unit,
                                     const char* format) {
    table.AddRow({name, FormatText(format, value),
                  std_dev != nullptr ? FormatText(format, (*std_dev).*member) : "unknown", unit});
  };
  const auto angle_row = [&table, std_dev](const char* name, double value,
                                           double FixedAngles::*member) {
    table.AddRow({name, FormatText("%.3f", Degrees(value)),
                  std_dev != nullptr ? FormatText("%.3f", Degrees(std_dev->angles.*member))
                                     : "unknown",
                  "degrees"});
  };
  row("s<sub>x</sub>", p.sx, &CalibrationParameters::sx, "mm/pixel", "%.6f");
  row("s<sub>y</sub>", p.sy, &CalibrationParameters::sy, "mm/pixel", "%.6f");
  row("x", p.x, &CalibrationParameters::x, "mm", "%.3f");
  row("y", p.y, &CalibrationParameters::y, "mm", "%.3f");
  row("z", p.z, &CalibrationParameters::z, "mm", "%.3f");
  angle_row("&alpha; (about z)", p.angles.alpha, &FixedAngles::alpha);
  angle_row("&beta; (about y)", p.angles.beta, &FixedAngles::beta);
  angle_row("&gamma; (about x)", p.angles.gamma, &FixedAngles::gamma);
  return table.Render() +
         "<p class=\"note\">Prager et al. 1998's parameters in canonical form: point_in_probe = "
         "R(&alpha;, &beta;, &gamma;) (s<sub>x</sub> u, s<sub>y</sub> v, 0) + (x, y, z), R = "
         "R<sub>z</sub>(&alpha;) R<sub>y</sub>(&beta;) R<sub>x</sub>(&gamma;) (x-y-z fixed "
         "angles, eq. 2).</p>\n";
}

std::string ConditionText(const ConditionNumbers& c) {
  return FormatText("all parameters %.3g; identifiable %.3g; identifiable and column scaled "
                    "<b>%.3g</b> %s",
                    c.all, c.identifiable, c.scaled,
                    c.scaled < 100 ? "(below 100: well conditioned)"
                                   : "(<b>above 100: some parameters are poorly determined</b>)");
}

std::string WarningsHtml(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return "<div class=\"ok\">No warnings.</div>\n";
  std::string html = "<div class=\"warnings\"><b>Warnings</b><ul>";
  for (const std::string& w : warnings) html += "<li>" + HtmlEscape(w) + "</li>";
  return html + "</ul></div>\n";
}

std::string ResidualPlots(const CalibrationReport& report) {
  if (report.residuals.empty()) return "<p class=\"note\">No residuals in the report.</p>\n";
  std::vector<double> residual, frame;
  std::vector<char> outlier;
  for (size_t i = 0; i < report.residuals.size(); ++i) {
    const ObservationResidual& r = report.residuals[i];
    residual.push_back(r.residual_mm);
    frame.push_back(r.frame >= 0 ? r.frame : static_cast<double>(i));
    outlier.push_back(r.inlier ? 0 : 1);
  }
  std::string html = "<figure>" +
                     SvgHistogram(MakeHistogram(residual, 24), {"residual (mm)", "observations"},
                                  report.rms_mm, "RMS") +
                     "<figcaption>Residual histogram: each observation's distance from where "
                     "the calibration puts it (outliers included).</figcaption></figure>\n";
  html += "<figure>" + SvgScatter(frame, residual, outlier, {"frame", "residual (mm)"}) +
          "<figcaption>Residual per frame; red crosses are observations rejected as "
          "outliers.</figcaption></figure>\n";
  return html;
}

std::string SignOff() {
  return HtmlSection(
      "Sign-off",
      "<table class=\"signature\"><tbody>"
      "<tr><td>Performed by: ______________________</td><td>Date: ____________</td></tr>"
      "<tr><td>Checked by: ______________________</td><td>Date: ____________</td></tr>"
      "<tr><td colspan=\"2\">Probe / sensor serial numbers: "
      "______________________________________</td></tr>"
      "</tbody></table>\n");
}

}  // namespace

std::string MatrixHtml(const ProbeFromImage& probe_from_image) {
  const Eigen::Matrix4d m = probe_from_image.Matrix4();
  std::string html =
      "<p><b>probe_from_image</b>: Image pixel (u, v, 0, 1) &rarr; Probe (mm), scales included "
      "(PLUS: ImageToProbe). Pixel origin at the centre of the top-left pixel, u to the right, "
      "v down.</p>\n<table class=\"matrix\"><tbody>";
  for (int row = 0; row < 4; ++row) {
    html += "<tr>";
    for (int col = 0; col < 4; ++col) {
      html += FormatText("<td%s>%.6f</td>", col == 3 ? " class=\"bar\"" : "", m(row, col));
    }
    html += "</tr>";
  }
  return html + "</tbody></table>\n";
}

std::string RenderCalibrationReportHtml(const CalibrationReport& report,
                                        const EvaluationTables* tables) {
  return RenderCalibrationReportHtml(report, tables, HtmlReportOptions{});
}

std::string RenderCalibrationReportHtml(const CalibrationReport& report,
                                        const EvaluationTables* tables,
                                        const HtmlReportOptions& options) {
  const std::string date = options.date.empty() ? CurrentDateText() : options.date;
  std::vector<std::pair<std::string, std::string>> summary = {
      {"Date", HtmlEscape(date)},
      {"Method", HtmlEscape(report.method) + " (" + HtmlEscape(MethodName(report.equations)) +
                     " equations), solver " + HtmlEscape(SolverName(report.solver))},
      {"Data", FormatText("%d frames used, %d rejected; %d of %zu observations kept as inliers "
                          "(%d equations)",
                          report.frames_used, report.frames_rejected, report.num_inliers(),
                          report.inlier_mask.size(), report.num_equations)},
      {"RMS residual", FormatText("%.3f mm", report.rms_mm)},
      {"Predicted precision of the corner",
       FormatText("%.3f mm at (u, v) = (%.0f, %.0f)", report.corner_precision_mm,
                  report.corner.x(), report.corner.y())},
  };
  if (tables != nullptr) {
    for (const std::string& s : tables->sources) summary.push_back({"Input", HtmlEscape(s)});
  }
  if (!options.command_line.empty()) {
    summary.push_back({"Command", "<code>" + HtmlEscape(options.command_line) + "</code>"});
  }
  std::string body = HtmlSection("Summary", MetaTable(summary) + WarningsHtml(report.warnings));
  body += HtmlSection("Calibration parameters",
                      ParametersTable(report.canonical, &report.parameter_std) +
                          MatrixHtml(report.probe_from_image));
  body += HtmlSection(
      "Quality",
      MetaTable({{"RMS residual (Prager et al. 1998, Table 3)",
                  FormatText("%.3f mm over %d equations", report.rms_mm, report.num_equations)},
                 {"Iterations", FormatText("%d%s", report.iterations,
                                           report.converged ? " (converged)" : " (NOT converged)")},
                 {"Condition numbers (Prager et al. 1998, Table 7)",
                  ConditionText(report.condition_numbers)},
                 {"Corner precision (predicted)",
                  FormatText("%.3f mm (from the covariance of the parameters)",
                             report.corner_precision_mm)}}));
  body += HtmlSection("Residuals", ResidualPlots(report));
  const int width = options.image_width > 0 ? options.image_width
                                            : static_cast<int>(report.corner.x()) + 1;
  const int height = options.image_height > 0 ? options.image_height
                                              : static_cast<int>(report.corner.y()) + 1;
  if (tables != nullptr && tables->calibration_residuals) {
    body += ValidationSection(*tables->calibration_residuals,
                              "Image-plane error map (the calibration's own data, not an "
                              "independent validation)",
                              width, height);
  }
  if (tables != nullptr) body += EvaluationSections(*tables, width, height);
  body += ReferencesHtml();
  body += SignOff();
  return HtmlPage(options.title, body);
}

std::string RenderEvaluationReportHtml(const std::vector<CalibrationFileSummary>& calibrations,
                                       const EvaluationTables& tables,
                                       const HtmlReportOptions& options) {
  const std::string date = options.date.empty() ? CurrentDateText() : options.date;
  std::vector<std::pair<std::string, std::string>> summary = {{"Date", HtmlEscape(date)}};
  for (const std::string& s : tables.sources) summary.push_back({"Input", HtmlEscape(s)});
  if (!options.command_line.empty()) {
    summary.push_back({"Command", "<code>" + HtmlEscape(options.command_line) + "</code>"});
  }
  std::string body = HtmlSection("Summary", MetaTable(summary));
  for (const CalibrationFileSummary& c : calibrations) {
    std::string html = MetaTable({{"File", HtmlEscape(c.source)},
                                  {"Description", HtmlEscape(c.description)},
                                  {"Computed", HtmlEscape(c.computation_date)},
                                  {"Estimation error (file)",
                                   FormatText("%.3f mm", c.estimation_error_mm)}});
    html += ParametersTable(c.probe_from_image.Parameters(), nullptr);
    html += MatrixHtml(c.probe_from_image);
    body += HtmlSection("Calibration " + c.source, html);
  }
  body += EvaluationSections(tables, options.image_width, options.image_height);
  body += ReferencesHtml();
  body += SignOff();
  return HtmlPage(options.title, body);
}

}  // namespace uscal
