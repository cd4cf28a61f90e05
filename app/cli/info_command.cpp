// uscal info FILE (cli.md): what a file holds, for any file uscal reads.
#include <iostream>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/io/file_description.h"

namespace uscal::cli {

void AddInfoCommand(CLI::App& app, int* exit_code) {
  CLI::App* info = app.add_subcommand(
      "info",
      "frames, image size, pixel type, orientation, transforms with OK/INVALID counts, timestamps "
      "(.igs.mha/.igs.mhd/.igs.nrrd); or the contents of a points CSV, lines CSV, calibration "
      "XML, ITK transform (.tfm/.txt/.h5), phantom JSON");
  auto file = std::make_shared<std::string>();
  info->add_option("FILE", *file, "the file to describe")->required();
  info->callback([file, exit_code] {
    *exit_code = RunReportingErrors([&] {
      std::cout << DescribeFile(*file);
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
