#pragma once
// `uscal bench <what>`: benchmarks that print one figure a line as `key: value unit`
// (cli.md). Never pass/fail. Each benchmark adds its own sub-subcommand to `bench`.
#include <CLI/CLI.hpp>
#include <string>

namespace uscal::cli {

// Prints "key: value unit" on stdout.
void PrintFigure(const std::string& key, double value, const std::string& unit);

// The default input of the benchmarks that read a recording.
inline constexpr const char* kWaterTank = "WaterTankBottomTranslationCombined.igs.mha";
// shared/data/<kWaterTank> beside an ancestor of the binary (build trees live in the clone) or
// of the working directory; "" if none.
std::string FindWaterTank();
// shared/data/<name> found the same way; "" if none.
std::string FindSharedData(const std::string& name);

// Declarations are added here, one line per benchmark, e.g.
// void AddBenchIo(CLI::App& bench, int* exit_code);
void AddBenchIo(CLI::App& bench, int* exit_code);
void AddBenchSimulate(CLI::App& bench, int* exit_code);
void AddBenchDetectLines(CLI::App& bench, int* exit_code);
void AddBenchSegmentWires(CLI::App& bench, int* exit_code);
void AddBenchCalibrate(CLI::App& bench, int* exit_code);
void AddBenchMemory(CLI::App& bench, int* exit_code);
void AddBenchLive(CLI::App& bench, int* exit_code);
void AddBenchCoverage(CLI::App& bench, int* exit_code);
void AddBenchNeeds(CLI::App& bench, int* exit_code);
void AddBenchMotionRange(CLI::App& bench, int* exit_code);

}  // namespace uscal::cli
