// uscal: the command line. Subcommands are added by app/cli/*_command.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/global_flags.h"
#include "core/util/input_file.h"

int main(int argc, char** argv) {
  CLI::App app{"uscal: calibration of tracked freehand 3-D ultrasound probes", "uscal"};
  app.require_subcommand(1);
  uscal::cli::AddGlobalFlags(app);
  int exit_code = uscal::cli::kExitOk;
  // Subcommands, in the order of cli.md.
  uscal::cli::AddInfoCommand(app, &exit_code);
  uscal::cli::AddSimulateCommand(app, &exit_code);
  uscal::cli::AddDetectLinesCommand(app, &exit_code);
  uscal::cli::AddSegmentWiresCommand(app, &exit_code);
  uscal::cli::AddCalibrateCommand(app, &exit_code);
  uscal::cli::AddPivotCommand(app, &exit_code);
  uscal::cli::AddRegisterPhantomCommand(app, &exit_code);
  uscal::cli::AddEvaluateCommand(app, &exit_code);
  uscal::cli::AddReproduceCommand(app, &exit_code);
  uscal::cli::AddConvertCommand(app, &exit_code);
  uscal::cli::AddRecordCommand(app, &exit_code);
  uscal::cli::AddTemporalCalibrateCommand(app, &exit_code);
  uscal::cli::AddBenchCommand(app, &exit_code);
  uscal::cli::AddDiagramsCommand(app, &exit_code);
  uscal::cli::AddServeCalibrationCommand(app, &exit_code);

  // A command never writes over one of its inputs (AtomicFileWriter refuses).
  uscal::RememberInputs(true);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Only a missing or unknown word can be about the subcommand; a bad value is its own.
    const bool about_subcommand = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr ||
                                  dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
    const std::string subcommand_error = about_subcommand ? uscal::cli::SubcommandError(app) : "";
    std::cerr << "uscal: " << (subcommand_error.empty() ? e.what() : subcommand_error)
              << " (see uscal --help)\n";
    return uscal::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "uscal: internal error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
