// uscal calibrate: probe_from_image from tracked points or a sequence with its detected
// lines (cli.md; core/calibration/calibrate.h). Prints the full report, writes the IGSTK
// XML (estimation_error = RMS residual in mm) and, on request, the report JSON
// (formats.md 2.5) and the printable HTML report (docs/evaluation.md). Exit 3 when the data cannot
// determine the calibration. With --plus-config, PLUS fCal's whole spatial calibration
// (docs/plus-workflow.md): the N-wire recordings are segmented, the method chosen by
// cross-validation within the calibration recording, the validation recording measured with PLUS's
// figures, and a copy of the device set written with the Image->Probe transform set.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/calibration_flags.h"
#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/phantom_definition_flag.h"
#include "app/cli/standard_output.h"
#include "core/calibration/calibrate.h"
#include "core/calibration/calibration_data.h"
#include "core/evaluation/calibration_residual_map.h"
#include "core/evaluation/html_report.h"
#include "core/evaluation/n_wire_workflow.h"
#include "core/io/igstk_xml.h"
#include "core/io/lines_csv.h"
#include "core/io/phantom_json.h"
#include "core/io/plus_config.h"
#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/segmentation/wire_recording_segmentation.h"
#include "core/io/slicer_transform_file.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct CalibrateArguments {
  std::string phantom;
  std::string points;
  std::string sequence;
  std::string lines;
  std::string phantom_def;
  std::string solver = "lm";
  bool ransac = false;
  bool near_edge_echo = false;
  std::optional<double> near_edge_half_width_mm;
  std::string covariance = "frame-clustered";
  double threshold = 0;  // 0: DefaultRansacThreshold(method)
  uint64_t seed = 0;
  int width = 0;
  int height = 0;
  std::string out;
  std::string report;
  std::string html;
  // PLUS fCal workflow
  std::string plus_config;
  std::string validation;
  std::string validation_points;
  std::string cost = "auto";
  bool reject_frames = false;
  bool estimate_pose = false;
  int folds = NWireSelectionOptions().folds;
  std::string plus_config_out;
  std::string slicer;  // an ITK transform for 3D Slicer (.tfm/.txt/.h5)
  std::string slicer_scene = "plus";
};

// The labelled dots of an N-wire recording (segmented) or of a points CSV, with
// PhantomToTracker = ReferenceToTracker x Phantom->Reference. Sets the image size of
// `options` from the recording when it is not given.
TrackedPoints NWireDots(const std::string& sequence, const std::string& points,
                        const WirePhantomSetup& setup, CalibrationOptions* options) {
  if (!points.empty()) return ReadPointsCsv(points);
  const SegmentedRecording recording =
      SegmentWireRecording(sequence, setup, WireSegmentationJobOptions{}, nullptr);
  std::printf("%s: %s\n", sequence.c_str(), recording.report.BriefReport().c_str());
  if (options->image_width == 0) options->image_width = recording.width;
  if (options->image_height == 0) options->image_height = recording.height;
  return recording.report.ToTrackedPoints(setup.reference_from_phantom);
}

NWireWorkflowOptions WorkflowOptions(const CalibrateArguments& args,
                                     const CalibrationOptions& calibration) {
  NWireWorkflowOptions options;
  options.base.calibration = calibration;
  options.base.estimate_pose = args.estimate_pose;
  options.selection.folds = args.folds;
  if (args.cost == "auto") {
    if (args.ransac || args.reject_frames) {
      throw InputError(
          "--ransac and --reject-frames choose a method: give --cost point-to-wire|middle-wire "
          "too");
    }
    return options;
  }
  const std::optional<NWireCost> cost = ParseNWireCost(args.cost);
  if (!cost)
    throw InputError("--cost: '" + args.cost + "' is not one of auto, point-to-wire, middle-wire");
  NWireCalibrationOptions method = options.base;
  method.cost = *cost;
  method.reject_frames = args.reject_frames;
  options.method = method;
  return options;
}

int RunCalibratePlusConfig(const CalibrateArguments& args, CalibrationOptions calibration) {
  if (args.sequence.empty() == args.points.empty()) {
    throw InputError(
        "--plus-config: give the calibration recording, --sequence CAL.igs.mha (or --points "
        "PTS.csv)");
  }
  if (!args.validation.empty() && !args.validation_points.empty()) {
    throw InputError("give --validation VAL.igs.mha or --validation-points VAL.csv, not both");
  }
  const WirePhantomSetup setup = LoadWirePhantomSetup(args.plus_config);
  if (!setup.from_plus_configuration) {
    throw InputError("--plus-config " + args.plus_config +
                     ": not a PLUS device set (<PlusConfiguration>)");
  }
  if (!setup.reference_from_phantom && args.points.empty()) {
    throw InputError(args.plus_config +
                     ": no Phantom->Reference transform: register the phantom first "
                     "(uscal register-phantom)");
  }
  const TrackedPoints dots = NWireDots(args.sequence, args.points, setup, &calibration);
  std::optional<TrackedPoints> validation;
  if (!args.validation.empty() || !args.validation_points.empty()) {
    validation = NWireDots(args.validation, args.validation_points, setup, &calibration);
  }
  const NWireWorkflowReport report = RunNWireWorkflow(
      dots, validation ? &*validation : nullptr, setup.phantom, WorkflowOptions(args, calibration));
  std::fputs(report.FullReport().c_str(), stdout);

  const CalibrationReport& calibrated = report.calibration.report;
  std::vector<std::pair<std::string, std::string>> outputs;
  outputs.emplace_back(args.out,
                       CalibrationXmlText(calibrated.probe_from_image, calibrated.rms_mm,
                                          "US calibration - N-wire phantom " + setup.phantom.name +
                                              " (uscal, " + report.method.Name() + ")",
                                          args.out));
  if (!args.report.empty()) outputs.emplace_back(args.report, calibrated.ToJson());
  if (!args.plus_config_out.empty()) {
    PlusTransformElement transform;
    transform.matrix = calibrated.probe_from_image.Matrix4();
    transform.error_mm = report.error_mm();
    outputs.emplace_back(args.plus_config_out,
                         PlusConfigurationFileWithTransform(args.plus_config, transform));
  }
  WriteFilesAtomically(outputs);
  return kExitOk;
}

CalibrationOptions CommonOptions(const CalibrateArguments& args, CalibrationMethod method) {
  const std::optional<CalibrationSolver> solver = ParseSolver(args.solver);
  if (!solver)
    throw InputError("--solver: '" + args.solver + "' is not one of lm, closed-form, detmer");
  if (args.threshold < 0) throw InputError("--threshold: must be > 0 mm");
  CalibrationOptions options;
  options.method = method;
  options.phantom_name = args.phantom;
  options.solver = *solver;
  options.use_ransac = args.ransac;
  options.near_edge_echo = args.near_edge_echo;
  options.near_edge_half_width_mm = args.near_edge_half_width_mm;
  if (args.covariance != "frame-clustered" && args.covariance != "independent") {
    throw InputError("--covariance: '" + args.covariance +
                     "' is not one of frame-clustered, independent");
  }
  options.frame_clustered_covariance = args.covariance == "frame-clustered";
  options.ransac.max_error = args.threshold > 0 ? args.threshold : DefaultRansacThreshold(method);
  options.ransac.seed = args.seed;
  options.image_width = args.width;
  options.image_height = args.height;
  options.source = args.points.empty() ? args.sequence : args.points;
  return options;
}

int RunCalibrate(const CalibrateArguments& args) {
  if (!args.plus_config.empty()) {
    if (!args.phantom.empty() || !args.lines.empty() || !args.phantom_def.empty()) {
      throw InputError(
          "--plus-config calibrates the device set's N-wire phantom: drop --phantom, --lines, "
          "--phantom-def");
    }
    return RunCalibratePlusConfig(args, CommonOptions(args, CalibrationMethod::kWirePhantom));
  }
  if (args.phantom.empty()) throw InputError("--phantom is required (or --plus-config CFG.xml)");
  // The pivot is a phantom of `uscal pivot`, not of a probe calibration.
  const std::optional<Phantom> phantom = ParsePhantom(args.phantom);
  if (!phantom || *phantom == Phantom::kPivot) {
    throw InputError("--phantom: '" + args.phantom +
                     "' is not one of cross-wire, pointer, three-wire, wire, single-wall, cambridge");
  }
  const bool from_points = !args.points.empty();
  const bool from_lines = !args.sequence.empty() || !args.lines.empty();
  if (from_points == from_lines) throw InputError("give either --points PTS.csv or --sequence SEQ --lines LINES.csv");
  if (from_lines && (args.sequence.empty() || args.lines.empty())) {
    throw InputError("--sequence and --lines go together");
  }
  const CalibrationMethod method = MethodOf(*phantom);
  if (from_lines && method != CalibrationMethod::kPlane) {
    throw InputError("--phantom " + args.phantom + " calibrates from clicked points: give --points PTS.csv");
  }

  CalibrationOptions options = CommonOptions(args, method);

  CalibrationFeatures features;
  features.phantom = *phantom;
  TrackedPoints points;
  TrackedSequence sequence;
  LineRecords lines;
  if (from_points) {
    options.source = args.points;
    points = ReadPointsCsv(args.points);
    features.points = &points;
  } else {
    options.source = args.lines;
    // The lines are detected already: the poses suffice, the pixels are not read.
    sequence = ReadSequenceMetafileWithoutPixels(args.sequence);
    lines = ReadLinesCsv(args.lines);
    features.sequence = &sequence;
    features.lines = &lines;
    if (options.image_width == 0) options.image_width = sequence.width;
    if (options.image_height == 0) options.image_height = sequence.height;
  }
  features.source = options.source;
  if (!args.phantom_def.empty()) {
    features.definition = ReadPhantomDefinition(PhantomDefinitionFile(args.phantom_def));
  } else if (!DefinitionFor(*phantom, std::nullopt) && NeedsDefinition(*phantom)) {
    throw InputError("--phantom " + args.phantom + " needs --phantom-def DEF.json "
                     "(docs/formats-conventions.md, \"Phantom definition\")");
  }
  const CalibrationData data = AssembleCalibrationData(features);
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);

  const CalibrationReport report = Calibrate(data, options);
  std::fputs(report.FullReport().c_str(), SummaryStream(args.out));
  // Every output is rendered first and written as one: a bad --html folder leaves no XML.
  std::vector<std::pair<std::string, std::string>> outputs;
  outputs.emplace_back(args.out, CalibrationXmlText(report.probe_from_image, report.rms_mm,
                                                    "US calibration - " + args.phantom + " phantom (uscal, solver " +
                                                        args.solver + ")",
                                                    args.out));
  if (!args.report.empty()) outputs.emplace_back(args.report, report.ToJson());
  if (!args.slicer.empty()) {
    outputs.emplace_back(
        args.slicer, SlicerTransformFileBytes(report.probe_from_image.Affine(),
                                              SlicerSceneFromFlag(args.slicer_scene), args.slicer));
  }
  if (!args.html.empty()) {
    EvaluationTables tables;
    tables.sources = from_points ? std::vector<std::string>{args.points}
                                 : std::vector<std::string>{args.sequence, args.lines};
    tables.calibration_residuals = ResidualsInImage(report, data);
    HtmlReportOptions html;
    html.image_width = options.image_width;
    html.image_height = options.image_height;
    outputs.emplace_back(args.html, RenderCalibrationReportHtml(report, &tables, html));
  }
  WriteFilesAtomically(outputs);
  return kExitOk;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CalibrateArguments>();
  CLI::App* cmd = app.add_subcommand("calibrate", "find probe_from_image from tracked points or detected lines");
  cmd->add_option(
      "--phantom", args->phantom,
      "cross-wire|pointer|three-wire|wire|single-wall|cambridge (required without --plus-config)");
  cmd->add_option("--points", args->points, "tracked points CSV (formats.md 2.1)");
  cmd->add_option("--sequence", args->sequence,
                  "tracked sequence (.igs.mha / .igs.mhd / .igs.nrrd), with --lines");
  cmd->add_option("--lines", args->lines, "lines CSV from uscal detect-lines (formats.md 2.2)");
  cmd->add_option("--phantom-def", args->phantom_def,
                  "phantom definition JSON (formats.md 2.3), or a built-in one's name (n-wire)");
  cmd->add_option("--solver", args->solver, "lm|closed-form|detmer")->capture_default_str();
  cmd->add_flag("--ransac", args->ransac, "reject gross outliers with RANSAC first");
  cmd->add_flag("--near-edge-echo", args->near_edge_echo,
                "plane phantoms: estimate the wall's echo offset toward the probe, the beam's "
                "elevational half-width times |n . e_elev| (Prager et al. 1998, Fig. 5); for a "
                "single wall");
  cmd->add_option("--near-edge-half-width", args->near_edge_half_width_mm,
                  "plane phantoms: the wall's echo offset with a known effective elevational "
                  "half-width h, mm, instead of estimating it (implies --near-edge-echo)");
  cmd->add_option("--covariance", args->covariance,
                  "frame-clustered (a frame's rows share its tracker error) | independent (the "
                  "textbook s^2 (J^T J)^-1)")
      ->capture_default_str();
  cmd->add_option("--threshold", args->threshold, "RANSAC inlier threshold, mm (default: 4 point target, pointer; 3 wire; 2 plane)");
  cmd->add_option("--seed", args->seed, "RANSAC seed")->capture_default_str();
  cmd->add_option("--width", args->width, "image width in pixels, for the corner precision (--points input)");
  cmd->add_option("--height", args->height, "image height in pixels, for the corner precision (--points input)");
  cmd->add_option("--out", args->out,
                  "calibration to write (IGSTK precomputed_transform XML; - for stdout)")
      ->required();
  cmd->add_option("--report", args->report, "report JSON to write (formats.md 2.5)");
  cmd->add_option("--html", args->html, "printable report to write (REPORT.html, self-contained)");
  cmd->add_option("--plus-config", args->plus_config,
                  "PLUS device set: calibrate its N-wire phantom from --sequence CAL.igs.mha "
                  "(docs/plus-workflow.md)");
  cmd->add_option("--validation", args->validation,
                  "--plus-config: a second recording, to validate on");
  cmd->add_option("--validation-points", args->validation_points,
                  "--plus-config: labelled dots of the validation recording (points CSV) instead");
  cmd->add_option(
         "--cost", args->cost,
         "--plus-config: auto (chosen by cross-validation) | point-to-wire | middle-wire (PLUS's)")
      ->capture_default_str();
  cmd->add_flag("--reject-frames", args->reject_frames,
                "--plus-config: drop frames with an outlying dot, refit");
  cmd->add_flag(
      "--estimate-pose", args->estimate_pose,
      "--plus-config: estimate a correction of Phantom->Reference too (Prager's 14 unknowns)");
  cmd->add_option("--folds", args->folds, "--plus-config --cost auto: cross-validation blocks")
      ->capture_default_str();
  cmd->add_option(
      "--plus-config-out", args->plus_config_out,
      "--plus-config: copy of the device set with Image->Probe set (Error = validation mean)");
  cmd->add_option("--slicer", args->slicer,
                  "also write the calibration for 3D Slicer (.tfm, .txt or .h5)");
  AddSlicerSceneOption(cmd, &args->slicer_scene);
  cmd->callback([args, exit_code] { *exit_code = RunReportingErrors([&] { return RunCalibrate(*args); }); });
}

}  // namespace uscal::cli
