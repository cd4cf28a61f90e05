#pragma once
// One function per subcommand (cli.md). Each adds its CLI11 subcommand to `app` with a
// callback that does the work; a callback returns its exit code through `*exit_code`.
#include <CLI/CLI.hpp>

namespace uscal::cli {

// Declarations are added here, one line per subcommand, e.g.
// void AddInfoCommand(CLI::App& app, int* exit_code);
void AddInfoCommand(CLI::App& app, int* exit_code);
void AddSimulateCommand(CLI::App& app, int* exit_code);
void AddDetectLinesCommand(CLI::App& app, int* exit_code);
void AddSegmentWiresCommand(CLI::App& app, int* exit_code);
void AddCalibrateCommand(CLI::App& app, int* exit_code);
void AddPivotCommand(CLI::App& app, int* exit_code);
void AddRegisterPhantomCommand(CLI::App& app, int* exit_code);
void AddEvaluateCommand(CLI::App& app, int* exit_code);
void AddReproduceCommand(CLI::App& app, int* exit_code);
void AddConvertCommand(CLI::App& app, int* exit_code);
void AddRecordCommand(CLI::App& app, int* exit_code);
void AddTemporalCalibrateCommand(CLI::App& app, int* exit_code);
void AddBenchCommand(CLI::App& app, int* exit_code);
void AddDiagramsCommand(CLI::App& app, int* exit_code);
void AddServeCalibrationCommand(CLI::App& app, int* exit_code);

}  // namespace uscal::cli
