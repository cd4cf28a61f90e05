// uscal evaluate {precision|reconstruction|accuracy|validate} (cli.md): the papers' precision
// and accuracy measures on calibrations read from files, printed, and with --html a printable
// report (JSON beside it, or where --json says). The flags fill EvaluationOptions; the work is
// RunEvaluation (core/evaluation/evaluation_run.h), which the studio's Evaluation tab runs too.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "app/cli/calibration_flags.h"
#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/phantom_definition_flag.h"
#include "app/cli/progress_line.h"
#include "core/evaluation/evaluation_run.h"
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

// --image-size W,H; 0 x 0 when not given (each measure has its default).
std::pair<int, int> ImageSize(const std::string& text) {
  if (text.empty()) return {0, 0};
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

// Runs the evaluation (a progress line on a terminal), prints the report and writes the
// files the flags ask for, all or none: every text is made (the HTML and the JSON, either may
// fail) before any file is written.
int EvaluateAndWrite(const EvaluationOptions& options, const ReportFlags& flags) {
  ProgressLine progress("");
  const JobControl control(progress.Callback());
  const EvaluationReport report = RunEvaluation(options, &control);
  progress.Finish();
  for (const CalibrationFileSummary& calibration : report.calibrations) {
    PrintStraighteningWarning(calibration.straightening_warning);
  }
  std::vector<std::pair<std::string, std::string>> files;
  if (!flags.html.empty()) files.emplace_back(flags.html, report.ToHtml());
  if (const std::string json_path = JsonPathFor(flags); !json_path.empty()) {
    files.emplace_back(json_path, report.ToJson());
  }
  const std::string text = report.FullReport();
  WriteFilesAtomically(files);
  std::printf("%s", text.c_str());
  for (const auto& file : files) std::printf("wrote %s\n", file.first.c_str());
  return kExitOk;
}

void SetImageSize(const ReportFlags& flags, EvaluationOptions* options) {
  std::tie(options->image_width, options->image_height) = ImageSize(flags.image_size);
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
  EvaluationOptions options;
  options.measure = EvaluationMeasure::kPrecision;
  options.calibration_files = args.calibrations;
  if (!args.corner.empty()) {
    const std::vector<double> corner = ParseNumbers(args.corner, 2, "--corner", "U,V");
    options.precision.corner = {corner[0], corner[1]};
  }
  std::string why;
  if (!options.precision.IsValid(&why)) throw InputError("--corner: " + why);
  SetImageSize(args.report, &options);
  options.command_line =
      "uscal evaluate precision (" + std::to_string(args.calibrations.size()) + " calibrations)";
  return EvaluateAndWrite(options, args.report);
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

EvaluationOptions PointsOptions(const PointsArguments& args, EvaluationMeasure measure) {
  EvaluationOptions options;
  options.measure = measure;
  options.calibration_files = {args.calibration};
  options.points_file = args.points;
  SetImageSize(args.report, &options);
  options.command_line = std::string("uscal evaluate ") + EvaluationMeasureName(measure) +
                         " --calibration " + args.calibration + " --points " + args.points;
  return options;
}

int RunReconstruction(const PointsArguments& args) {
  return EvaluateAndWrite(PointsOptions(args, EvaluationMeasure::kReconstruction),
                          args.report);
}

int RunAccuracy(const PointsArguments& args) {
  EvaluationOptions options = PointsOptions(args, EvaluationMeasure::kAccuracy);
  options.distances_file = args.distances;
  options.command_line += " --distances " + args.distances;
  return EvaluateAndWrite(options, args.report);
}

void SetTargetFromFlags(const PointsArguments& args, EvaluationOptions* options) {
  ValidationTarget& target = options->target;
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
  options->phantom_definition_file = PhantomDefinitionFile(args.phantom_def);
}

int RunValidate(const PointsArguments& args) {
  EvaluationOptions options = PointsOptions(args, EvaluationMeasure::kValidation);
  SetTargetFromFlags(args, &options);
  options.validation.best_fraction = args.best_fraction;
  std::string why;
  if (!options.validation.IsValid(&why)) throw InputError("--best-fraction: " + why);
  options.command_line += " --phantom " + args.phantom;
  return EvaluateAndWrite(options, args.report);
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
      "evaluate", "precision and accuracy of calibrations (Prager et al. 1998; Yaniv et al. "
                  "2011; Detmer et al. 1994)");
  evaluate->require_subcommand(1);

  auto precision = std::make_shared<PrecisionArguments>();
  CLI::App* precision_command = evaluate->add_subcommand(
      "precision",
      "calibration precision of repeated calibrations: the corner's |Delta R x| over all pairs "
      "(Prager et al. 1998, eq. 9, Table 4) and the distance of every image point (Yaniv et "
      "al. 2011)");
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
                   "labelled point target (Prager et al. 1998, eq. 10, Table 5) and the "
                   "statistics of Detmer et al. 1994",
                   reconstruction)
      ->callback([reconstruction, exit_code] {
        *exit_code = RunReportingErrors([&] { return RunReconstruction(*reconstruction); });
      });

  auto accuracy = std::make_shared<PointsArguments>();
  CLI::App* accuracy_command = AddPointsCommand(
      evaluate, "accuracy",
      "reconstruction accuracy: errors of known distances between labelled points, all view "
      "combinations (Prager et al. 1998, Table 6)",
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
                               "DEF.json, or a built-in one's name (n-wire): the wires "
                               "(--phantom wire; labels name them)");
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
