#include "core/evaluation/evaluation_histograms.h"

namespace uscal {

EvaluationHistogram PrecisionHistogram(const CalibrationPrecisionReport& report) {
  return {"calibration precision",
          "Distribution of the corner's displacement between pairs of calibrations.",
          {"|\u0394Rx| (mm)", "pairs of calibrations"},
          MakeHistogram(report.distances_mm, 20),
          report.summary.mean,
          "mean"};
}

EvaluationHistogram ReconstructionPrecisionHistogram(const ReconstructionPrecisionReport& report) {
  return {"reconstruction precision",
          "Distance between the reconstructions of the same point seen from two views.",
          {"|\u0394Tx| (mm)", "pairs of views"},
          report.histogram,
          report.summary.mean,
          "mean"};
}

EvaluationHistogram AccuracyHistogram(const ReconstructionAccuracyReport& report) {
  return {"reconstruction accuracy",
          "Measured minus true distance, all estimates.",
          {"distance error (mm)", "estimates"},
          MakeHistogram(report.errors_mm, 24),
          report.summary.mean,
          "mean"};
}

EvaluationHistogram ValidationHistogram(const ValidationReport& report) {
  std::vector<double> errors;
  errors.reserve(report.points.size());
  for (const ValidationReport::PointError& p : report.points) errors.push_back(p.error_3d_mm);
  return {"validation",
          "Distribution of the 3-D errors.",
          {"3-D error (mm)", "points"},
          MakeHistogram(errors, 24),
          report.error_3d.mean,
          "mean"};
}

EvaluationHistogram DifferenceHistogram(const CalibrationDifferenceReport& report) {
  return {"operator variability",
          "Distances between corresponding image points mapped by two calibrations.",
          {"distance (mm)", "image points"},
          report.histogram,
          report.summary.median,
          "median"};
}

std::vector<EvaluationHistogram> EvaluationHistograms(const EvaluationTables& tables) {
  std::vector<EvaluationHistogram> histograms;
  if (tables.calibration_precision) {
    histograms.push_back(PrecisionHistogram(*tables.calibration_precision));
  }
  if (tables.reconstruction_precision) {
    histograms.push_back(ReconstructionPrecisionHistogram(*tables.reconstruction_precision));
  }
  if (tables.reconstruction_accuracy) {
    histograms.push_back(AccuracyHistogram(*tables.reconstruction_accuracy));
  }
  if (tables.validation) histograms.push_back(ValidationHistogram(*tables.validation));
  if (tables.calibration_difference) {
    histograms.push_back(DifferenceHistogram(*tables.calibration_difference));
  }
  return histograms;
}

}  // namespace uscal
