#include "core/evaluation/evaluation_sections.h"

#include <algorithm>
#include <cmath>

#include "core/evaluation/evaluation_histograms.h"
#include "core/evaluation/html_text.h"
#include "core/evaluation/svg_plot.h"

namespace uscal {
namespace {

std::string Figure(const std::string& svg, const std::string& caption) {
  return "<figure>" + svg + "<figcaption>" + HtmlEscape(caption) + "</figcaption></figure>\n";
}

std::string HistogramFigure(const EvaluationHistogram& h) {
  return Figure(SvgHistogram(h.histogram, h.labels, h.marker, h.marker_label), h.caption);
}

std::string Count(int64_t n) { return FormatText("%lld", static_cast<long long>(n)); }

std::string Paragraph(const std::string& text) {
  return "<p class=\"note\">" + HtmlEscape(text) + "</p>\n";
}

std::string NormalityCell(const NormalityTestReport& n) {
  if (!n.applicable) return "n/a (fewer than 5 points)";
  const std::string p = n.p_above_0_1 ? "p &gt; 0.10" : FormatText("p = %.3f", n.lilliefors_p_value);
  return FormatText("D = %.3f, ", n.statistic) + p +
         (n.ConsistentWithNormal() ? ", normal" : ", <b>not normal</b>");
}

// Image size for the maps when none is known: the largest u, v seen, rounded up.
std::pair<int, int> MapSize(const ValidationReport& report, int width, int height) {
  if (width > 0 && height > 0) return {width, height};
  double u_max = 1, v_max = 1;
  for (const ValidationReport::PointError& e : report.points) {
    u_max = std::max(u_max, e.u);
    v_max = std::max(v_max, e.v);
  }
  const auto round_up = [](double x) { return 16 * static_cast<int>(std::ceil((x + 1) / 16)); };
  return {round_up(u_max), round_up(v_max)};
}

}  // namespace

std::string Mm(double value) { return FormatText("%.2f", value); }

std::string CalibrationPrecisionSection(const CalibrationPrecisionReport& r) {
  std::string html = Paragraph(FormatText(
      "How far the image point (u, v) = (%.0f, %.0f), the bottom-right corner, moves relative "
      "to the position sensor between two calibrations, over all %lld pairs of the %zu "
      "calibrations (Prager et al. 1998, eq. 9).",
      r.corner.x(), r.corner.y(), static_cast<long long>(r.summary.count),
      r.corner_in_probe.size()));
  html += HtmlTable({"|&Delta;<sup>R</sup>x|", "No. observations", "Mean (mm)", "Max (mm)",
                     "Std. dev. (mm)", "Median (mm)"})
              .AddRow({"calibration precision", Count(r.summary.count), Mm(r.summary.mean),
                       Mm(r.summary.max), Mm(r.summary.std_dev), Mm(r.summary.median)})
              .Render();
  html += HistogramFigure(PrecisionHistogram(r));
  return HtmlSection("Calibration precision (Prager et al. 1998, Table 4)", html);
}

std::string ReconstructionPrecisionSection(const ReconstructionPrecisionReport& r) {
  std::string html = Paragraph(
      "A point target seen from many views, each mapped to 3-D with the calibration and its "
      "own tracker pose: the distance between every pair of reconstructions (Prager et al. "
      "1998, eq. "
      "10), and the cloud described as Detmer et al. 1994 does (Table 2).");
  html += HtmlTable({"|&Delta;<sup>T</sup>x|", "No. observations", "Mean (mm)", "Max (mm)",
                     "Std. dev. (mm)", "Median (mm)"})
              .AddRow({"reconstruction precision", Count(r.summary.count), Mm(r.summary.mean),
                       Mm(r.summary.max), Mm(r.summary.std_dev), Mm(r.summary.median)})
              .Render();
  for (const ReconstructionPrecisionReport::Target& t : r.targets) {
    const PointCloudReport& c = t.cloud;
    html += "<h3>Target " + HtmlEscape(t.label.empty() ? std::string("(unlabelled)") : t.label) +
            FormatText(": %zu views</h3>\n", t.reconstructed.size());
    HtmlTable table({"", "x", "y", "z"});
    table.AddRow({"Mean location (mm)", Mm(c.mean.x()), Mm(c.mean.y()), Mm(c.mean.z())});
    table.AddRow({"St. dev. around mean (mm)", Mm(c.std_dev.x()), Mm(c.std_dev.y()),
                  Mm(c.std_dev.z())});
    table.AddRow({"Range around mean (mm)", Mm(c.range.x()), Mm(c.range.y()), Mm(c.range.z())});
    table.AddRow({"Normality (Kolmogorov-Smirnov, Lilliefors)", NormalityCell(c.normality[0]),
                  NormalityCell(c.normality[1]), NormalityCell(c.normality[2])});
    html += table.Render();
    html += Paragraph(FormatText(
        "RMS location uncertainty (vector sum of the standard deviations): %.2f mm. "
        "Correlations x-y %.2f, x-z %.2f, y-z %.2f.",
        c.rms_location_uncertainty, c.correlation_xy, c.correlation_xz, c.correlation_yz));
  }
  html += HistogramFigure(ReconstructionPrecisionHistogram(r));
  return HtmlSection(
      "Reconstruction precision (Prager et al. 1998, Table 5; Detmer et al. 1994, Table 2)", html);
}

std::string ReconstructionAccuracySection(const ReconstructionAccuracyReport& r) {
  std::string html = Paragraph(
      "Known distances between points, each estimated with every combination of the views of "
      "its two points; the error is the estimate minus the true distance (Prager et al. 1998, "
      "Table 6).");
  html += HtmlTable({"Distance error", "No. observations", "Mean (mm)",
                     "Std. dev. (&sigma;<sub>n-1</sub>) (mm)", "Min (mm)", "Max (mm)"})
              .AddRow({"reconstruction accuracy", Count(r.summary.count), Mm(r.summary.mean),
                       Mm(r.summary.std_dev), Mm(r.summary.min), Mm(r.summary.max)})
              .Render();
  HtmlTable pairs({"Points", "True (mm)", "Views", "Mean error (mm)", "Std. dev. (mm)",
                   "Min (mm)", "Max (mm)"});
  for (const ReconstructionAccuracyReport::PairResult& p : r.pairs) {
    pairs.AddRow({HtmlEscape(p.known.label_a + " - " + p.known.label_b), Mm(p.known.distance_mm),
                  FormatText("%d x %d", p.views_a, p.views_b), Mm(p.errors.mean),
                  Mm(p.errors.std_dev), Mm(p.errors.min), Mm(p.errors.max)});
  }
  html += pairs.Render();
  html += HistogramFigure(AccuracyHistogram(r));
  return HtmlSection("Reconstruction accuracy (Prager et al. 1998, Table 6)", html);
}

std::string ValidationSection(const ValidationReport& r, const std::string& title,
                              int image_width, int image_height) {
  std::string html;
  html += HtmlTable({"Points", "Mean 3-D error (mm)", "Std. dev. (mm)", "Median (mm)",
                     "Max (mm)",
                     FormatText("Best %.0f%%: mean (mm)", r.best_fraction * 100),
                     "Best: std. dev. (mm)", "In-plane mean (px)", "In-plane RMS (px)"})
              .AddRow({Count(r.error_3d.count), Mm(r.error_3d.mean), Mm(r.error_3d.std_dev),
                       Mm(r.error_3d.median), Mm(r.error_3d.max), Mm(r.best_mean_mm),
                       Mm(r.best_std_mm), Mm(r.in_plane_px.mean), Mm(r.in_plane_px.rms)})
              .Render();
  html += Paragraph(FormatText(
      "3-D error: distance of each reconstructed point from the known %s. In-plane error: "
      "observed pixel minus where the known geometry crosses the image. \"Best %.0f%%\": the "
      "%d smallest errors, as PLUS reports them (population standard deviation).",
      ValidationKindName(r.kind), r.best_fraction * 100, r.best_count));
  for (const std::string& w : r.warnings) html += Paragraph("Warning: " + w);
  std::vector<double> errors, index;
  std::vector<Eigen::Vector2d> uv;
  for (size_t i = 0; i < r.points.size(); ++i) {
    errors.push_back(r.points[i].error_3d_mm);
    index.push_back(r.points[i].frame >= 0 ? r.points[i].frame : static_cast<double>(i));
    uv.emplace_back(r.points[i].u, r.points[i].v);
  }
  html += HistogramFigure(ValidationHistogram(r));
  html += Figure(SvgScatter(index, errors, {}, {"frame", "3-D error (mm)"}),
                 "3-D error of each point, by frame.");
  const auto [w, h] = MapSize(r, image_width, image_height);
  html += Figure(SvgImagePointMap(w, h, uv, errors, "mm"),
                 "Image-plane error map: each point at its pixel, coloured by its 3-D error.");
  return HtmlSection(title, html);
}

std::string CalibrationDifferenceSection(const CalibrationDifferenceReport& r) {
  std::string html = Paragraph(FormatText(
      "Every pixel of a %d x %d image mapped into the Probe frame by two calibrations; the "
      "distance between the two positions, over all %lld pairs of the %d calibrations (seed "
      "001, operator variability).",
      r.width, r.height, static_cast<long long>(r.pairs), r.calibrations));
  html += HtmlTable({"Image points x pairs", "Median (mm)", "Std. dev. (mm)", "Mean (mm)",
                     "Min (mm)", "Max (mm)"})
              .AddRow({Count(r.summary.count), Mm(r.summary.median), Mm(r.summary.std_dev),
                       Mm(r.summary.mean), Mm(r.summary.min), Mm(r.summary.max)})
              .Render();
  html += HistogramFigure(DifferenceHistogram(r));
  html += Figure(SvgImageGridMap(r.mean_map, "mm"),
                 "Where in the image the calibrations disagree (mean over the pairs).");
  return HtmlSection("Calibration difference (Yaniv et al. 2011)", html);
}

std::string EvaluationSections(const EvaluationTables& tables, int image_width, int image_height) {
  std::string html;
  if (tables.calibration_precision) html += CalibrationPrecisionSection(*tables.calibration_precision);
  if (tables.reconstruction_precision) {
    html += ReconstructionPrecisionSection(*tables.reconstruction_precision);
  }
  if (tables.reconstruction_accuracy) {
    html += ReconstructionAccuracySection(*tables.reconstruction_accuracy);
  }
  if (tables.validation) {
    html += ValidationSection(*tables.validation, "Validation on an independent set", image_width,
                              image_height);
  }
  if (tables.calibration_difference) {
    html += CalibrationDifferenceSection(*tables.calibration_difference);
  }
  return html;
}

}  // namespace uscal
