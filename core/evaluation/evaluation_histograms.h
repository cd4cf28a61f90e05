#pragma once
// The histogram of each evaluation measure, as the printable report draws it (SVG) and as the
// studio's Evaluation tab draws it (Qt Charts): the same bins, labels, marker and caption.
#include <limits>
#include <string>
#include <vector>

#include "core/evaluation/evaluation_tables.h"
#include "core/evaluation/svg_plot.h"

namespace uscal {

struct EvaluationHistogram {
  std::string measure;  // "calibration precision", ...
  std::string caption;  // what the bars count, in a sentence
  PlotLabels labels;
  Histogram histogram;
  double marker = std::numeric_limits<double>::quiet_NaN();  // the mean (median for Yaniv 2011)
  std::string marker_label;
};

EvaluationHistogram PrecisionHistogram(const CalibrationPrecisionReport& report);
EvaluationHistogram ReconstructionPrecisionHistogram(const ReconstructionPrecisionReport& report);
EvaluationHistogram AccuracyHistogram(const ReconstructionAccuracyReport& report);
EvaluationHistogram ValidationHistogram(const ValidationReport& report);
EvaluationHistogram DifferenceHistogram(const CalibrationDifferenceReport& report);

// Those of the measures present in `tables` (not the calibration's own residuals), in the
// order of the report's sections.
std::vector<EvaluationHistogram> EvaluationHistograms(const EvaluationTables& tables);

}  // namespace uscal
