#include <cstdio>
#include <filesystem>

#include "app/cli/bench.h"
#include "app/cli/commands.h"

namespace uscal::cli {

void PrintFigure(const std::string& key, double value, const std::string& unit) {
  std::printf("%s: %.6g %s\n", key.c_str(), value, unit.c_str());
  std::fflush(stdout);
}

std::string FindSharedData(const std::string& name) {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  for (const std::filesystem::path& start : {exe.parent_path(), std::filesystem::current_path()}) {
    for (std::filesystem::path dir = start; !dir.empty(); dir = dir.parent_path()) {
      const std::filesystem::path candidate = dir / "shared" / "data" / name;
      if (std::filesystem::exists(candidate, error)) return candidate.string();
      if (dir == dir.parent_path()) break;
    }
  }
  return "";
}

std::string FindWaterTank() { return FindSharedData(kWaterTank); }

void AddBenchCommand(CLI::App& app, int* exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks: print figures, never pass/fail");
  bench->require_subcommand(1);
  // Benchmarks, one line each.
  AddBenchIo(*bench, exit_code);
  AddBenchSimulate(*bench, exit_code);
  AddBenchDetectLines(*bench, exit_code);
  AddBenchSegmentWires(*bench, exit_code);
  AddBenchCalibrate(*bench, exit_code);
  AddBenchMemory(*bench, exit_code);
  AddBenchLive(*bench, exit_code);
  AddBenchCoverage(*bench, exit_code);
  AddBenchNeeds(*bench, exit_code);
  AddBenchMotionRange(*bench, exit_code);
}

}  // namespace uscal::cli
