#pragma once
// One evaluation as `uscal evaluate precision|reconstruction|accuracy|validate` runs it and
// as the studio's Evaluation tab runs it (the same function, so the same numbers): read the
// calibrations and the points, run the measures of the papers (docs/references.md), and give
// the tables, the text
// the CLI prints, the JSON and the printable HTML report (html_report.h).
#include <string>
#include <vector>

#include "core/evaluation/evaluation_tables.h"
#include "core/evaluation/html_report.h"
#include "core/util/job_control.h"

namespace uscal {

enum class EvaluationMeasure {
  kPrecision,       // >= 2 calibrations: Prager 1998 eq. 9, Table 4, and Yaniv 2011's variability
  kReconstruction,  // 1 calibration + views of point targets: Prager 1998 eq. 10, Table 5
  kAccuracy,        // 1 calibration + views of pins + known distances: Table 6
  kValidation,      // 1 calibration + an independent set against known geometry
};
// The `uscal evaluate` subcommand: "precision", "reconstruction", "accuracy", "validate".
const char* EvaluationMeasureName(EvaluationMeasure measure);
// The report's title: "Calibration precision", ...
const char* EvaluationMeasureTitle(EvaluationMeasure measure);

struct EvaluationOptions {
  EvaluationMeasure measure = EvaluationMeasure::kPrecision;
  // Calibrations already in memory (the studio's current session), evaluated first.
  std::vector<CalibrationFileSummary> calibrations;
  // Calibration files (IGSTK XML, PLUS XML, ITK .tfm), evaluated after `calibrations`.
  // kPrecision needs at least two calibrations in all, the other measures exactly one.
  std::vector<std::string> calibration_files;
  std::string points_file;     // tracked points CSV (docs/formats.md 2.1); all but kPrecision
  std::string distances_file;  // kAccuracy: label_a,label_b,distance_mm (docs/evaluation.md)
  // kValidation: the known geometry. A kWire target takes its wires from
  // phantom_definition_file (docs/formats.md 2.3) when that is given.
  ValidationTarget target;
  std::string phantom_definition_file;
  ValidationOptions validation;
  CalibrationPrecisionOptions precision;  // kPrecision: the corner followed
  // Image size in pixels for the image-plane maps and the pixels of Yaniv 2011's variability.
  // 0 x 0: kPrecision takes the corner + 1, the others let the report choose.
  int image_width = 0;
  int image_height = 0;
  std::string command_line;  // shown in the report's "Data" section when not empty

  bool IsValid(std::string* why) const;
};

struct EvaluationReport {
  EvaluationMeasure measure = EvaluationMeasure::kPrecision;
  std::string title;
  std::string command_line;
  std::vector<CalibrationFileSummary> calibrations;  // in the order evaluated
  EvaluationTables tables;
  int image_width = 0;
  int image_height = 0;

  std::string BriefReport() const;  // a line per measure
  std::string FullReport() const;   // what `uscal evaluate` prints
  std::string ToJson() const;       // what --json writes: title, calibrations, evaluation
  // What --html writes (one self-contained page); `date` empty: now.
  std::string ToHtml(const std::string& date = "") const;
};

// Throws InputError naming the file (and the line or key) when an input cannot be read or
// does not fit the measure, or when !options.IsValid(). Reports its stages on `control`.
EvaluationReport RunEvaluation(const EvaluationOptions& options,
                               const JobControl* control = nullptr);

}  // namespace uscal
