// uscal convert CAL.xml --to {igstk|plus|tfm} --out FILE (cli.md): a calibration from one of the
// files that carry one into another (formats.md 1.2-1.4; .tfm conventions in
// docs/formats-conventions.md).
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/standard_output.h"
#include "core/io/calibration_file.h"
#include "core/util/errors.h"

namespace uscal::cli {

namespace {
struct ConvertArguments {
  std::string input;
  std::string to;
  std::string out;
};
}  // namespace

void AddConvertCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ConvertArguments>();
  CLI::App* convert = app.add_subcommand(
      "convert", "convert a calibration (IGSTK XML, PLUS XML or .tfm) to igstk, plus or tfm");
  convert->add_option("CAL", args->input, "calibration file: IGSTK or PLUS XML, or ITK .tfm")->required();
  convert->add_option("--to", args->to, "output format")
      ->required()
      ->check(CLI::IsMember({"igstk", "plus", "tfm"}));
  convert->add_option("--out", args->out, "output file (written atomically; - for stdout)")
      ->required();
  convert->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] {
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
