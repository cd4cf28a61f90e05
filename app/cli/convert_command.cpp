// uscal convert CAL --to {igstk|plus|tfm|h5} --out FILE [--slicer-scene plus|ras] (cli.md): a
// calibration from one of the files that carry one into another (docs/formats.md 1.2-1.4; the
// Slicer scene conventions in docs/formats-conventions.md). A matrix the reader straightens
// (PLUS's) is written straight, with one warning line.
// And `convert RESULTS.xml --to points`: the labelled wire dots of a PLUS fCal results file
// as a points CSV (docs/formats.md 2.1), to compare against.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/calibration_flags.h"
#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/standard_output.h"
#include "core/io/calibration_file.h"
#include "core/io/plus_calibration_results.h"
#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "core/util/errors.h"

namespace uscal::cli {

namespace {
struct ConvertArguments {
  std::string input;
  std::string to;
  std::string out;
  std::string recording = "calibration";
  std::string plus_config;
  std::string slicer_scene = "plus";
  std::string input_slicer_scene = "plus";
};

int ConvertPlusResultsToPoints(const ConvertArguments& args) {
  const PlusCalibrationResults results = ReadPlusCalibrationResults(args.input);
  const std::vector<PlusResultsFrame>& frames =
      args.recording == "validation" ? results.validation_frames : results.calibration_frames;
  std::optional<Eigen::Matrix4d> reference_from_phantom;
  if (!args.plus_config.empty()) {
    reference_from_phantom = ReadPlusTransformXml(args.plus_config, "Phantom", "Reference").matrix;
  }
  const TrackedPoints points = PlusResultsPoints(frames, reference_from_phantom);
  WritePointsCsv(points, args.out);
  std::cout << "wrote " << args.out << ": " << points.size() << " dots of "
            << CountSegmentedFrames(frames) << " of " << frames.size() << " " << args.recording
            << " frames segmented by PLUS\n";
  return kExitOk;
}
}  // namespace

void AddConvertCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ConvertArguments>();
  CLI::App* convert = app.add_subcommand(
      "convert",
      "convert a calibration (IGSTK XML, PLUS XML, ITK .tfm/.txt/.h5) to igstk, plus, "
      "tfm or h5, or a PLUS fCal results file's dots to points");
  convert
      ->add_option("CAL", args->input,
                   "calibration file: IGSTK or PLUS XML (a device set or fCal's results), or "
                   "an ITK transform .tfm/.txt/.h5; PLUS results XML for --to points")
      ->required();
  convert->add_option("--to", args->to, "output format")
      ->required()
      ->check(CLI::IsMember({"igstk", "plus", "tfm", "h5", "points"}));
  convert
      ->add_option("--recording", args->recording,
                   "--to points: the results' calibration or validation frames")
      ->check(CLI::IsMember({"calibration", "validation"}))
      ->capture_default_str();
  convert->add_option("--plus-config", args->plus_config,
                      "--to points: device set whose Phantom->Reference gives PhantomToTracker");
  convert->add_option("--out", args->out, "output file (written atomically; - for stdout)")
      ->required();
  AddSlicerSceneOption(convert, &args->slicer_scene);
  convert
      ->add_option("--input-slicer-scene", args->input_slicer_scene,
                   "convention of an input ITK file without uscal's marker (plus: saved "
                   "from a SlicerIGT scene; ras: from a volume-reader scene)")
      ->check(CLI::IsMember({"plus", "ras"}))
      ->capture_default_str();
  convert->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] {
      if (args->to == "points") return ConvertPlusResultsToPoints(*args);
      CalibrationFormat format = CalibrationFormat::kIgstk;
      if (!ParseCalibrationFormat(args->to, &format)) {
        throw InputError("--to " + args->to + ": expected igstk, plus, tfm or h5");
      }
      if (format == CalibrationFormat::kH5) {
        RefuseStandardOutput("--out", args->out, "an HDF5 transform file (binary)");
      }
      CalibrationReadOptions options;
      options.unmarked_slicer_scene = SlicerSceneFromFlag(args->input_slicer_scene);
      const SlicerScene scene = SlicerSceneFromFlag(args->slicer_scene);
      const CalibrationRecord calibration = ReadCalibrationFile(args->input, options);
      PrintStraighteningWarning(calibration.StraighteningWarning(args->input));
      WriteCalibrationFile(calibration, format, args->out, scene);
      std::string written = "wrote " + args->out + " (" + args->to;
      if (format == CalibrationFormat::kTfm || format == CalibrationFormat::kH5) {
        written += ", slicer scene " + args->slicer_scene;
      }
      std::fprintf(SummaryStream(args->out), "%s)\n", written.c_str());
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
