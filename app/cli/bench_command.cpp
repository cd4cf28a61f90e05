#include <cstdio>

#include "app/cli/bench.h"
#include "app/cli/commands.h"

namespace uscal::cli {

void PrintFigure(const std::string& key, double value, const std::string& unit) {
  std::printf("%s: %.6g %s\n", key.c_str(), value, unit.c_str());
  std::fflush(stdout);
}

void AddBenchCommand(CLI::App& app, int* exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks: print figures, never pass/fail");
  bench->require_subcommand(1);
  // Benchmarks, one line each.
  AddBenchIo(*bench, exit_code);
  AddBenchSimulate(*bench, exit_code);
  AddBenchDetectLines(*bench, exit_code);
  AddBenchCalibrate(*bench, exit_code);
}

}  // namespace uscal::cli
