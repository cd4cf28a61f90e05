#pragma once
// The evaluation results that go into one report (HTML and JSON): whichever measures were
// run. A calibration report shows them below the calibration; `uscal evaluate` shows them
// with the calibrations it read.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/evaluation/calibration_difference.h"
#include "core/evaluation/calibration_precision.h"
#include "core/evaluation/reconstruction_accuracy.h"
#include "core/evaluation/reconstruction_precision.h"
#include "core/evaluation/validation.h"

namespace uscal {

struct EvaluationTables {
  std::optional<CalibrationPrecisionReport> calibration_precision;        // Prager 1998 Table 4
  std::optional<ReconstructionPrecisionReport> reconstruction_precision;  // Table 5, Detmer 1994
  std::optional<ReconstructionAccuracyReport> reconstruction_accuracy;    // Table 6
  std::optional<ValidationReport> validation;                             // independent set
  std::optional<CalibrationDifferenceReport> calibration_difference;      // Yaniv 2011
  // The calibration's own observations against the geometry it estimated, per image point
  // (calibration_residual_map.h): the image-plane error map of a calibration report. Not an
  // independent validation, and shown as such.
  std::optional<ValidationReport> calibration_residuals;
  // The files the evaluation read, in order (for the report's "Data" section).
  std::vector<std::string> sources;

  bool empty() const;
  nlohmann::json ToJson() const;
};

}  // namespace uscal
