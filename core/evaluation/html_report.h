#pragma once
// The printable report (issue 6): one self-contained HTML page (inline CSS and SVG, nothing
// fetched) a clinic can print and file. For a calibration: date, method, data (frames used
// and rejected), the parameters with their uncertainty, the matrix with its frames named,
// RMS, condition numbers, warnings, plots (residual histogram, residual per frame, image-plane
// error map), then the evaluation tables when there are any, and lines to sign.
#include <string>
#include <vector>

#include "core/calibration/calibration_report.h"
#include "core/evaluation/evaluation_tables.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct HtmlReportOptions {
  std::string title = "Ultrasound probe calibration report";
  std::string date;          // the report's date line; empty: now (local time)
  std::string command_line;  // shown under "Data" when not empty
  // Image size for the image-plane maps; 0: the calibration's corner + 1, else the largest
  // u, v seen.
  int image_width = 0;
  int image_height = 0;
};

// What `uscal calibrate ... --html R.html` writes. `tables` may be nullptr; fill
// tables->calibration_residuals (calibration_residual_map.h) for the image-plane error map.
std::string RenderCalibrationReportHtml(const CalibrationReport& report,
                                        const EvaluationTables* tables);
std::string RenderCalibrationReportHtml(const CalibrationReport& report,
                                        const EvaluationTables* tables,
                                        const HtmlReportOptions& options);

// A calibration read from a file (IGSTK XML: no run behind it, only the matrix and the
// error the file states).
struct CalibrationFileSummary {
  std::string source;            // the file
  std::string description;
  std::string computation_date;
  double estimation_error_mm = 0;
  ProbeFromImage probe_from_image;
  // The straightening the reader did (calibration_straightening.h), "" when none.
  std::string straightening_warning;
};

// What `uscal evaluate ... --html R.html` writes: the calibrations evaluated, then the tables.
std::string RenderEvaluationReportHtml(const std::vector<CalibrationFileSummary>& calibrations,
                                       const EvaluationTables& tables,
                                       const HtmlReportOptions& options);

// The 3x4 matrix as an HTML table with its frames named (used by both pages).
std::string MatrixHtml(const ProbeFromImage& probe_from_image);

}  // namespace uscal
