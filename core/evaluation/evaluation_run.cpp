#include "core/evaluation/evaluation_run.h"

#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/evaluation/distances_csv.h"
#include "core/evaluation/evaluated_calibration.h"
#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

constexpr int kMaxImageSide = 16384;

bool NeedsOneCalibration(EvaluationMeasure measure) {
  return measure != EvaluationMeasure::kPrecision;
}

nlohmann::json CalibrationJson(const CalibrationFileSummary& c) {
  const Eigen::Matrix4d m = c.probe_from_image.Matrix4();
  std::vector<double> numbers;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) numbers.push_back(m(r, k));
  }
  nlohmann::json j = {{"source", c.source},
                      {"description", c.description},
                      {"computation_date", c.computation_date},
                      {"estimation_error_mm", c.estimation_error_mm},
                      {"probe_from_image", numbers}};
  if (!c.straightening_warning.empty()) j["straightened"] = c.straightening_warning;
  return j;
}

void RunPrecision(const EvaluationOptions& options, EvaluationReport* report) {
  std::vector<ProbeFromImage> calibrations;
  for (const CalibrationFileSummary& c : report->calibrations) {
    calibrations.push_back(c.probe_from_image);
  }
  if (report->image_width == 0) {
    report->image_width = static_cast<int>(options.precision.corner.x()) + 1;
    report->image_height = static_cast<int>(options.precision.corner.y()) + 1;
  }
  report->tables.calibration_precision =
      EvaluateCalibrationPrecision(calibrations, options.precision);
  CalibrationDifferenceOptions difference;
  difference.width = report->image_width;
  difference.height = report->image_height;
  std::string why;
  if (!difference.IsValid(&why)) throw InputError("image size: " + why);
  report->tables.calibration_difference = EvaluateCalibrationDifference(calibrations, difference);
}

// Everything an evaluation reads, read before anything is computed: a bad file is found
// before any work, and the measures below are pure functions of these. Except the points of
// kReconstruction, which are streamed (checked as a file here, row by row later): a bad row
// then ends the evaluation before any output is written, all the same.
struct EvaluationInputs {
  TrackedPoints points;                          // kAccuracy, kValidation
  std::vector<KnownDistance> distances;          // kAccuracy
  std::optional<PhantomDefinition> wires;        // kValidation with a definition file
};

EvaluationInputs LoadInputs(const EvaluationOptions& options, EvaluationReport* report,
                            const JobControl* control) {
  for (const CalibrationFileSummary& c : options.calibrations) {
    report->tables.sources.push_back(c.source);
  }
  const int64_t files = static_cast<int64_t>(options.calibration_files.size());
  for (int64_t i = 0; i < files; ++i) {
    ReportProgress(control, "reading the calibrations", i, files);
    const std::string& path = options.calibration_files[static_cast<size_t>(i)];
    report->calibrations.push_back(
        ReadCalibrationForEvaluation(path, options.image_width, options.image_height));
    report->tables.sources.push_back(path);
  }
  EvaluationInputs inputs;
  if (options.measure == EvaluationMeasure::kPrecision) return inputs;
  report->tables.sources.push_back(options.points_file);
  if (options.measure == EvaluationMeasure::kReconstruction) {
    // Streamed while evaluated (below); the file's kind and size cap are checked now.
    CheckInputFile(options.points_file, InputKind::kCsv);
    return inputs;
  }
  inputs.points = ReadPointsCsv(options.points_file);
  if (options.measure == EvaluationMeasure::kAccuracy) {
    inputs.distances = ReadDistancesCsv(options.distances_file);
    report->tables.sources.push_back(options.distances_file);
  }
  if (options.measure == EvaluationMeasure::kValidation &&
      !options.phantom_definition_file.empty()) {
    inputs.wires = ReadPhantomDefinition(options.phantom_definition_file);
    report->tables.sources.push_back(options.phantom_definition_file);
  }
  return inputs;
}

void RunValidation(const EvaluationOptions& options, const EvaluationInputs& inputs,
                   EvaluationReport* report) {
  ValidationTarget target = options.target;
  if (inputs.wires) target.wires = *inputs.wires;
  try {
    report->tables.validation = ValidateCalibration(
        inputs.points, report->calibrations.front().probe_from_image, target, options.validation);
  } catch (const InputError& e) {
    throw InputError(options.points_file + ": " + e.what());  // the rows are the points file's
  }
}

}  // namespace

const char* EvaluationMeasureName(EvaluationMeasure measure) {
  switch (measure) {
    case EvaluationMeasure::kPrecision: return "precision";
    case EvaluationMeasure::kReconstruction: return "reconstruction";
    case EvaluationMeasure::kAccuracy: return "accuracy";
    case EvaluationMeasure::kValidation: return "validate";
  }
  return "?";
}

const char* EvaluationMeasureTitle(EvaluationMeasure measure) {
  switch (measure) {
    case EvaluationMeasure::kPrecision: return "Calibration precision";
    case EvaluationMeasure::kReconstruction: return "Reconstruction precision";
    case EvaluationMeasure::kAccuracy: return "Reconstruction accuracy";
    case EvaluationMeasure::kValidation: return "Validation on an independent set";
  }
  return "?";
}

bool EvaluationOptions::IsValid(std::string* why) const {
  const size_t count = calibrations.size() + calibration_files.size();
  const std::string name = EvaluationMeasureName(measure);
  if (measure == EvaluationMeasure::kPrecision && count < 2) {
    *why = "calibration precision: give at least two calibrations";
    return false;
  }
  if (NeedsOneCalibration(measure) && count != 1) {
    *why = name + ": give exactly one calibration (" + std::to_string(count) + " given)";
    return false;
  }
  if (NeedsOneCalibration(measure) && points_file.empty()) {
    *why = name + ": give the points CSV";
    return false;
  }
  if (measure == EvaluationMeasure::kAccuracy && distances_file.empty()) {
    *why = "accuracy: give the distances CSV (label_a,label_b,distance_mm)";
    return false;
  }
  if (measure == EvaluationMeasure::kValidation &&
      target.kind == ValidationTarget::Kind::kWire && target.wires.wires.empty() &&
      phantom_definition_file.empty()) {
    *why = "validate: a wire phantom needs its definition (DEF.json, docs/formats.md 2.3)";
    return false;
  }
  const bool no_size = image_width == 0 && image_height == 0;
  if (!no_size && (image_width < 2 || image_height < 2 || image_width > kMaxImageSide ||
                   image_height > kMaxImageSide)) {
    *why = "image size " + std::to_string(image_width) + " x " + std::to_string(image_height) +
           ": W and H must be 2 to " + std::to_string(kMaxImageSide) + " pixels";
    return false;
  }
  return precision.IsValid(why) && validation.IsValid(why);
}

EvaluationReport RunEvaluation(const EvaluationOptions& options, const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  EvaluationReport report;
  report.measure = options.measure;
  report.title = EvaluationMeasureTitle(options.measure);
  report.command_line = options.command_line;
  report.image_width = options.image_width;
  report.image_height = options.image_height;
  report.calibrations = options.calibrations;
  const EvaluationInputs inputs = LoadInputs(options, &report, control);
  ReportProgress(control, "evaluating", 0, 1);
  if (options.measure == EvaluationMeasure::kPrecision) {
    RunPrecision(options, &report);
  } else {
    const ProbeFromImage& calibration = report.calibrations.front().probe_from_image;
    switch (options.measure) {
      case EvaluationMeasure::kReconstruction:
        // Only the reconstructed points are held, not the rows (a 5,000-frame recording).
        report.tables.reconstruction_precision = EvaluateReconstructionPrecision(
            [&options](const std::function<void(const TrackedPoint&)>& visit) {
              ForEachPointInCsv(options.points_file, visit);
            },
            calibration);
        break;
      case EvaluationMeasure::kAccuracy:
        report.tables.reconstruction_accuracy =
            EvaluateReconstructionAccuracy(inputs.points, inputs.distances, calibration);
        break;
      case EvaluationMeasure::kValidation: RunValidation(options, inputs, &report); break;
      case EvaluationMeasure::kPrecision: break;
    }
  }
  ReportProgress(control, "evaluating", 1, 1);
  return report;
}

namespace {

// The text `section` gives for each table the evaluation has, in report order.
template <typename Section>
std::string EachTableText(const EvaluationTables& tables, Section section) {
  std::string text;
  if (tables.calibration_precision) text += section(*tables.calibration_precision);
  if (tables.calibration_difference) text += section(*tables.calibration_difference);
  if (tables.reconstruction_precision) text += section(*tables.reconstruction_precision);
  if (tables.reconstruction_accuracy) text += section(*tables.reconstruction_accuracy);
  if (tables.validation) text += section(*tables.validation);
  return text;
}

}  // namespace

std::string EvaluationReport::BriefReport() const {
  return EachTableText(tables, [](const auto& table) { return table.BriefReport(); });
}

std::string EvaluationReport::FullReport() const {
  return EachTableText(tables, [](const auto& table) { return table.FullReport(); });
}

std::string EvaluationReport::ToJson() const {
  nlohmann::json j;
  j["title"] = title;
  j["calibrations"] = nlohmann::json::array();
  for (const CalibrationFileSummary& c : calibrations) {
    j["calibrations"].push_back(CalibrationJson(c));
  }
  j["evaluation"] = tables.ToJson();
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string EvaluationReport::ToHtml(const std::string& date) const {
  HtmlReportOptions options;
  options.title = title;
  options.date = date;
  options.command_line = command_line;
  options.image_width = image_width;
  options.image_height = image_height;
  return RenderEvaluationReportHtml(calibrations, tables, options);
}

}  // namespace uscal
