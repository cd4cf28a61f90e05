// uscal convert CAL.xml --to {igstk|plus|tfm} --out FILE (cli.md): a calibration from one of the
// files that carry one into another (formats.md 1.2-1.4; .tfm conventions in
// docs/formats-conventions.md). And `convert RESULTS.xml --to points`: the labelled wire dots
// of a PLUS fCal results file as a points CSV (formats.md 2.1), to compare against.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
      "convert a calibration (IGSTK XML, PLUS XML or .tfm) to igstk, plus or tfm, "
      "or a PLUS fCal results file's dots to points");
  convert
      ->add_option(
          "CAL", args->input,
          "calibration file: IGSTK or PLUS XML, or ITK .tfm; PLUS results XML for --to points")
      ->required();
  convert->add_option("--to", args->to, "output format")
      ->required()
      ->check(CLI::IsMember({"igstk", "plus", "tfm", "points"}));
  convert
      ->add_option("--recording", args->recording,
                   "--to points: the results' calibration or validation frames")
      ->check(CLI::IsMember({"calibration", "validation"}))
      ->capture_default_str();
  convert->add_option("--plus-config", args->plus_config,
                      "--to points: device set whose Phantom->Reference gives PhantomToTracker");
  convert->add_option("--out", args->out, "output file (written atomically; - for stdout)")
      ->required();
  convert->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] {
      if (args->to == "points") return ConvertPlusResultsToPoints(*args);
      CalibrationFormat format = CalibrationFormat::kIgstk;
      if (!ParseCalibrationFormat(args->to, &format)) {
        throw InputError("--to " + args->to + ": expected igstk, plus or tfm");
      }
      WriteCalibrationFile(ReadCalibrationFile(args->input), format, args->out);
      std::fprintf(SummaryStream(args->out), "wrote %s (%s)\n", args->out.c_str(),
                   args->to.c_str());
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
