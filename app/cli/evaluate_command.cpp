// uscal evaluate {precision|reconstruction|accuracy|validate} (cli.md): the seeds' precision
// and accuracy measures (core/evaluation) on calibrations read from IGSTK XML files, printed,
// and with --html a printable report (JSON beside it, or where --json says).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/evaluation/evaluated_calibration.h"
#include "core/evaluation/distances_csv.h"
#include "core/evaluation/evaluation_tables.h"
#include "core/evaluation/html_report.h"
#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

// Flags every evaluate subcommand has.
struct ReportFlags {
  std::string html;
  std::string json;
  std::string image_size;  // "W,H"
};

void AddReportFlags(CLI::App* command, ReportFlags* flags) {
  command->add_option("--html", flags->html,
                      "write a printable report (REPORT.html; JSON beside it unless --json)");
  command->add_option("--json", flags->json, "write the figures as JSON");
  command->add_option("--image-size", flags->image_size,
                      "W,H: image size for the image-plane maps (pixels)");
}

// "639,479" -> {639, 479}; exactly `count` finite numbers.
std::vector<double> ParseNumbers(const std::string& text, size_t count, const std::string& flag,
                                 const std::string& shape) {
  std::vector<double> numbers;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      throw InputError(flag + " '" + text + "': '" + item + "' is not a number (expected " +
                       shape + ")");
    }
    numbers.push_back(value);
  }
  if (numbers.size() != count) {
    throw InputError(flag + " '" + text + "': expected " + shape + ", " +
                     std::to_string(count) + " numbers separated by commas");
  }
  return numbers;
}

std::pair<int, int> ImageSize(const std::string& text, int default_width, int default_height) {
  if (text.empty()) return {default_width, default_height};
  const std::vector<double> size = ParseNumbers(text, 2, "--image-size", "W,H");
  if (size[0] < 2 || size[1] < 2 || size[0] > 16384 || size[1] > 16384 ||
      size[0] != std::floor(size[0]) || size[1] != std::floor(size[1])) {
    throw InputError("--image-size '" + text + "': W and H must be whole numbers of pixels, 2 to 16384");
  }
  return {static_cast<int>(size[0]), static_cast<int>(size[1])};
}

std::string JsonPathFor(const ReportFlags& flags) {
  if (!flags.json.empty()) return flags.json;
  if (flags.html.empty()) return "";
  const size_t dot = flags.html.rfind('.');
  const size_t slash = flags.html.rfind('/');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? flags.html.substr(0, dot) : flags.html) + ".json";
}

nlohmann::json CalibrationJson(const CalibrationFileSummary& c) {
  const Eigen::Matrix4d m = c.probe_from_image.Matrix4();
  std::vector<double> numbers;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) numbers.push_back(m(r, k));
  }
  return {{"source", c.source},
          {"description", c.description},
          {"computation_date", c.computation_date},
          {"estimation_error_mm", c.estimation_error_mm},
          {"probe_from_image", numbers}};
}

void WriteReports(const ReportFlags& flags, const std::string& title, const std::string& command,
                  const std::vector<CalibrationFileSummary>& calibrations,
                  const EvaluationTables& tables, int image_width, int image_height) {
  if (!flags.html.empty()) {
    HtmlReportOptions options;
    options.title = title;
    options.command_line = command;
    options.image_width = image_width;
    options.image_height = image_height;
    WriteFileAtomically(flags.html, RenderEvaluationReportHtml(calibrations, tables, options));
    std::printf("wrote %s\n", flags.html.c_str());
  }
  const std::string json_path = JsonPathFor(flags);
  if (!json_path.empty()) {
    nlohmann::json j;
    j["title"] = title;
    j["calibrations"] = nlohmann::json::array();
    for (const CalibrationFileSummary& c : calibrations) j["calibrations"].push_back(CalibrationJson(c));
    j["evaluation"] = tables.ToJson();
    WriteFileAtomically(json_path, j.dump(2) + "\n");
    std::printf("wrote %s\n", json_path.c_str());
  }
}

// --- precision ---------------------------------------------------------------------------

struct PrecisionArguments {
  std::vector<std::string> calibrations;
  std::string corner;
  ReportFlags report;
};

int RunPrecision(const PrecisionArguments& args) {
  if (args.calibrations.size() < 2) {
    throw InputError("uscal evaluate precision: give at least two calibration files");
  }
  CalibrationPrecisionOptions precision;
  if (!args.corner.empty()) {
    const std::vector<double> corner = ParseNumbers(args.corner, 2, "--corner", "U,V");
    precision.corner = {corner[0], corner[1]};
  }
  std::string why;
  if (!precision.IsValid(&why)) throw InputError("--corner: " + why);
  const auto [width, height] =
      ImageSize(args.report.image_size, static_cast<int>(precision.corner.x()) + 1,
                static_cast<int>(precision.corner.y()) + 1);
  std::vector<CalibrationFileSummary> files;
  std::vector<ProbeFromImage> calibrations;
  EvaluationTables tables;
  for (const std::string& path : args.calibrations) {
    files.push_back(ReadCalibrationForEvaluation(path));
    calibrations.push_back(files.back().probe_from_image);
    tables.sources.push_back(path);
  }
  tables.calibration_precision = EvaluateCalibrationPrecision(calibrations, precision);
  CalibrationDifferenceOptions difference;
  difference.width = width;
  difference.height = height;
  if (!difference.IsValid(&why)) throw InputError("--image-size: " + why);
  tables.calibration_difference = EvaluateCalibrationDifference(calibrations, difference);
  std::printf("%s%s", tables.calibration_precision->FullReport().c_str(),
              tables.calibration_difference->FullReport().c_str());
  WriteReports(args.report, "Calibration precision",
               "uscal evaluate precision (" + std::to_string(files.size()) + " calibrations)",
               files, tables, width, height);
  return kExitOk;
}

// --- reconstruction, accuracy, validate: one calibration and a points CSV -----------------

struct PointsArguments {
  std::string calibration;
  std::string points;
  std::string distances;    // accuracy
  std::string phantom = "point";  // validate
  std::string phantom_def;  // validate --phantom wire
  std::string target;       // validate --phantom point: X,Y,Z in the Phantom frame
  std::string plane;        // validate --phantom plane: NX,NY,NZ,D
  double best_fraction = ValidationOptions{}.best_fraction;
  ReportFlags report;
};

int RunReconstruction(const PointsArguments& args) {
  const CalibrationFileSummary file = ReadCalibrationForEvaluation(args.calibration);
  const TrackedPoints points = ReadPointsCsv(args.points);
  EvaluationTables tables;
  tables.sources = {args.calibration, args.points};
  tables.reconstruction_precision = EvaluateReconstructionPrecision(points, file.probe_from_image);
  std::printf("%s", tables.reconstruction_precision->FullReport().c_str());
  const auto [width, height] = ImageSize(args.report.image_size, 0, 0);
  WriteReports(args.report, "Reconstruction precision",
               "uscal evaluate reconstruction --calibration " + args.calibration + " --points " +
                   args.points,
               {file}, tables, width, height);
  return kExitOk;
}

int RunAccuracy(const PointsArguments& args) {
  const CalibrationFileSummary file = ReadCalibrationForEvaluation(args.calibration);
  const TrackedPoints points = ReadPointsCsv(args.points);
  const std::vector<KnownDistance> distances = ReadDistancesCsv(args.distances);
  EvaluationTables tables;
  tables.sources = {args.calibration, args.points, args.distances};
  tables.reconstruction_accuracy =
      EvaluateReconstructionAccuracy(points, distances, file.probe_from_image);
  std::printf("%s", tables.reconstruction_accuracy->FullReport().c_str());
  const auto [width, height] = ImageSize(args.report.image_size, 0, 0);
  WriteReports(args.report, "Reconstruction accuracy",
               "uscal evaluate accuracy --calibration " + args.calibration + " --points " +
                   args.points + " --distances " + args.distances,
               {file}, tables, width, height);
  return kExitOk;
}

ValidationTarget TargetFromFlags(const PointsArguments& args) {
  ValidationTarget target;
  if (args.phantom == "point") {
    target.kind = ValidationTarget::Kind::kPoint;
    if (!args.target.empty()) {
      const std::vector<double> p = ParseNumbers(args.target, 3, "--target", "X,Y,Z in mm");
      target.point_in_phantom = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  } else if (args.phantom == "wire") {
    if (args.phantom_def.empty()) {
      throw InputError("--phantom wire needs --phantom-def DEF.json (the wires, formats.md 2.3)");
    }
    target.kind = ValidationTarget::Kind::kWire;
    target.wires = ReadPhantomDefinition(args.phantom_def);
  } else if (args.phantom == "plane") {
    if (args.plane.empty()) {
      throw InputError("--phantom plane needs --plane NX,NY,NZ,D (the points x with N.x = D, mm)");
    }
    const std::vector<double> p = ParseNumbers(args.plane, 4, "--plane", "NX,NY,NZ,D");
    target.kind = ValidationTarget::Kind::kPlane;
    target.plane_normal = Eigen::Vector3d(p[0], p[1], p[2]);
    target.plane_offset = p[3];
  } else {
    throw InputError("--phantom '" + args.phantom + "' is not one of point|wire|plane");
  }
  return target;
}

int RunValidate(const PointsArguments& args) {
  const ValidationTarget target = TargetFromFlags(args);
  ValidationOptions options;
  options.best_fraction = args.best_fraction;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--best-fraction: " + why);
  const CalibrationFileSummary file = ReadCalibrationForEvaluation(args.calibration);
  const TrackedPoints points = ReadPointsCsv(args.points);
  EvaluationTables tables;
  tables.sources = {args.calibration, args.points};
  if (!args.phantom_def.empty()) tables.sources.push_back(args.phantom_def);
  try {
    tables.validation = ValidateCalibration(points, file.probe_from_image, target, options);
  } catch (const InputError& e) {
    throw InputError(args.points + ": " + e.what());  // the rows are the points file's
  }
  std::printf("%s", tables.validation->FullReport().c_str());
  const auto [width, height] = ImageSize(args.report.image_size, 0, 0);
  WriteReports(args.report, "Validation on an independent set",
               "uscal evaluate validate --calibration " + args.calibration + " --points " +
                   args.points + " --phantom " + args.phantom,
               {file}, tables, width, height);
  return kExitOk;
}

CLI::App* AddPointsCommand(CLI::App* evaluate, const char* name, const char* help,
                           const std::shared_ptr<PointsArguments>& args) {
  CLI::App* command = evaluate->add_subcommand(name, help);
  command->add_option("--calibration", args->calibration, "CAL.xml (IGSTK precomputed_transform; PLUS XML and ITK .tfm work too)")
      ->required();
  command->add_option("--points", args->points, "PTS.csv (tracked points, formats.md 2.1)")
      ->required();
  AddReportFlags(command, &args->report);
  return command;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, int* exit_code) {
  CLI::App* evaluate = app.add_subcommand(
      "evaluate", "precision and accuracy of calibrations (seeds 000, 001, 002)");
  evaluate->require_subcommand(1);

  auto precision = std::make_shared<PrecisionArguments>();
  CLI::App* precision_command = evaluate->add_subcommand(
      "precision",
      "calibration precision of repeated calibrations: the corner's |Delta R x| over all pairs "
      "(seed 000, eq. 9, Table 4) and the distance of every image point (seed 001)");
  precision_command->add_option("calibrations", precision->calibrations, "CAL1.xml CAL2.xml ...")
      ->required();
  precision_command->add_option("--corner", precision->corner,
                                "U,V: the image point followed (default 639,479)");
  AddReportFlags(precision_command, &precision->report);
  precision_command->callback([precision, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunPrecision(*precision); });
  });

  auto reconstruction = std::make_shared<PointsArguments>();
  AddPointsCommand(evaluate, "reconstruction",
                   "reconstruction precision: |Delta T x| over all pairs of views of each "
                   "labelled point target (seed 000, eq. 10, Table 5) and seed 002's statistics",
                   reconstruction)
      ->callback([reconstruction, exit_code] {
        *exit_code = RunReportingErrors([&] { return RunReconstruction(*reconstruction); });
      });

  auto accuracy = std::make_shared<PointsArguments>();
  CLI::App* accuracy_command = AddPointsCommand(
      evaluate, "accuracy",
      "reconstruction accuracy: errors of known distances between labelled points, all view "
      "combinations (seed 000, Table 6)",
      accuracy);
  accuracy_command
      ->add_option("--distances", accuracy->distances,
                   "DIST.csv: label_a,label_b,distance_mm (docs/evaluation.md)")
      ->required();
  accuracy_command->callback([accuracy, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunAccuracy(*accuracy); });
  });

  auto validate = std::make_shared<PointsArguments>();
  CLI::App* validate_command = AddPointsCommand(
      evaluate, "validate",
      "validation on an independent set: 3-D and in-plane error of each point against a "
      "phantom of known geometry",
      validate);
  validate_command->add_option("--phantom", validate->phantom, "point|wire|plane")
      ->capture_default_str();
  validate_command->add_option("--phantom-def", validate->phantom_def,
                               "DEF.json: the wires (--phantom wire; labels name them)");
  validate_command->add_option("--target", validate->target,
                               "X,Y,Z: the point target in the Phantom frame, mm (--phantom "
                               "point, unless the rows carry TipInTracker)");
  validate_command->add_option("--plane", validate->plane,
                               "NX,NY,NZ,D: the plane N.x = D in the Phantom frame (--phantom plane)");
  validate_command->add_option("--best-fraction", validate->best_fraction,
                               "fraction of the smallest errors for the 'best' figures (PLUS: 0.95)")
      ->capture_default_str();
  validate_command->callback([validate, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunValidate(*validate); });
  });
}

}  // namespace uscal::cli
