// uscal: the command line. Subcommands are added by app/cli/*_command.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/util/input_file.h"

int main(int argc, char** argv) {
  CLI::App app{"uscal: calibration of tracked freehand 3-D ultrasound probes"};
  app.require_subcommand(1);
  int exit_code = uscal::cli::kExitOk;
  // Before the subcommand (uscal --max-input-mb 1000 info big.csv): set as soon as it is parsed.
  app.add_option_function<long long>(
         "--max-input-mb",
         [](long long megabytes) { uscal::SetInputSizeLimitOverride(static_cast<std::uint64_t>(megabytes) * 1'000'000); },
         "Largest text input read, MB (default 256 for CSV, 16 for JSON, XML and other text; "
         "also USCAL_MAX_INPUT_MB)")
      ->check(CLI::PositiveNumber)
      ->trigger_on_parse();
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
    std::cerr << "uscal: " << e.what() << " (see uscal --help)\n";
    return uscal::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "uscal: internal error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
