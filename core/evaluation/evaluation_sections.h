#pragma once
// The HTML sections of the evaluation measures, one per measure, for the reports
// (html_report.h). Each takes the measure's report and returns a <section>.
#include <string>

#include "core/evaluation/evaluation_tables.h"

namespace uscal {

std::string CalibrationPrecisionSection(const CalibrationPrecisionReport& report);
std::string ReconstructionPrecisionSection(const ReconstructionPrecisionReport& report);
std::string ReconstructionAccuracySection(const ReconstructionAccuracyReport& report);
// `title` tells an independent validation from the calibration's own residuals.
std::string ValidationSection(const ValidationReport& report, const std::string& title,
                              int image_width, int image_height);
std::string CalibrationDifferenceSection(const CalibrationDifferenceReport& report);

// All present measures of `tables` except calibration_residuals, in the order above.
std::string EvaluationSections(const EvaluationTables& tables, int image_width, int image_height);

// "12.34" with two decimals, the precision of Prager 1998's tables.
std::string Mm(double value);

}  // namespace uscal
