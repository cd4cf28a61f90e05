// uscal convert CAL --to {igstk|plus|tfm|h5} --out FILE [--slicer-scene plus|ras] (cli.md): a
// calibration from one of the files that carry one into another (docs/formats.md 1.2-1.4; the
// Slicer scene conventions in docs/formats-conventions.md). A matrix the reader straightens
// (PLUS's) is written straight, with one warning line.
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/calibration_flags.h"
#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/io/calibration_file.h"
#include "core/util/errors.h"

namespace uscal::cli {

namespace {
struct ConvertArguments {
  std::string input;
  std::string to;
  std::string out;
  std::string slicer_scene = "plus";
  std::string input_slicer_scene = "plus";
};
}  // namespace

void AddConvertCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ConvertArguments>();
  CLI::App* convert = app.add_subcommand(
      "convert",
      "convert a calibration (IGSTK XML, PLUS XML, ITK .tfm/.txt/.h5) to igstk, plus, "
      "tfm or h5");
  convert
      ->add_option("CAL", args->input,
                   "calibration file: IGSTK or PLUS XML (a device set or fCal's results), or "
                   "an ITK transform .tfm/.txt/.h5")
      ->required();
  convert->add_option("--to", args->to, "output format")
      ->required()
      ->check(CLI::IsMember({"igstk", "plus", "tfm", "h5"}));
  convert->add_option("--out", args->out, "output file (written atomically)")->required();
  AddSlicerSceneOption(convert, &args->slicer_scene);
  convert
      ->add_option("--input-slicer-scene", args->input_slicer_scene,
                   "convention of an input ITK file without uscal's marker (plus: saved "
                   "from a SlicerIGT scene; ras: from a volume-reader scene)")
      ->check(CLI::IsMember({"plus", "ras"}))
      ->capture_default_str();
  convert->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] {
      CalibrationFormat format = CalibrationFormat::kIgstk;
      if (!ParseCalibrationFormat(args->to, &format)) {
        throw InputError("--to " + args->to + ": expected igstk, plus, tfm or h5");
      }
      CalibrationReadOptions options;
      options.unmarked_slicer_scene = SlicerSceneFromFlag(args->input_slicer_scene);
      const SlicerScene scene = SlicerSceneFromFlag(args->slicer_scene);
      const CalibrationRecord calibration = ReadCalibrationFile(args->input, options);
      PrintStraighteningWarning(calibration.StraighteningWarning(args->input));
      WriteCalibrationFile(calibration, format, args->out, scene);
      std::cout << "wrote " << args->out << " (" << args->to;
      if (format == CalibrationFormat::kTfm || format == CalibrationFormat::kH5) {
        std::cout << ", slicer scene " << args->slicer_scene;
      }
      std::cout << ")\n";
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
