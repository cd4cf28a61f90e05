// uscal bench coverage: the sweep behind the live calibration's "needed" coverage
// (docs/live-calibration.md, "Thresholds"). For each seed a simulated scan (the paper
// protocol, the simulator's tracker noise and images) is fed to the live calibration frame
// by frame; at its first good enough solve (corner precision below the target, scaled
// condition number below the limit) the coverage of each motion is printed. The least of
// each over the seeds is what a scan held before it could be good enough. The needs
// themselves are minima found by narrowing one motion at a time (`uscal bench needs`).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/session/live_needs_sweep.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct BenchCoverageArguments {
  std::string phantom = "cambridge";
  int seeds = 10;
  int frames = 900;
  double frame_rate = 30;
  int step = 15;
  double target_mm = 0.5;
  double max_condition = 100;
};

int RunBenchCoverage(const BenchCoverageArguments& args) {
  const std::optional<Phantom> phantom = ParsePhantom(args.phantom);
  if (!phantom || MethodOf(*phantom) != CalibrationMethod::kPlane) {
    throw InputError("--phantom: '" + args.phantom + "' is not one of single-wall, cambridge");
  }
  if (args.seeds < 1 || args.step < 1) throw InputError("--seeds, --step: at least 1");
  std::vector<std::vector<double>> least;
  int good = 0;
  for (int seed = 1; seed <= args.seeds; ++seed) {
    SimulationOptions simulation;
    simulation.phantom = *phantom;
    simulation.seed = static_cast<uint64_t>(seed);
    simulation.frames = args.frames;
    simulation.frame_rate_hz = args.frame_rate;
    const SimulatedScan scan = Simulate(simulation);
    LiveCalibrationOptions options = LiveCalibrationOptions::For(*phantom);
    options.solve_every_frames = args.step;
    options.target_mm = args.target_mm;
    options.max_condition = args.max_condition;
    std::string why;
    if (!options.IsValid(&why)) throw InputError("bench coverage: " + why);
    // The live calibration itself, every step on the calling thread (deterministic).
    const std::optional<LiveCalibrationStatus> first_good = FirstGoodEnough(scan.sequence, options);
    const std::string key = "seed_" + std::to_string(seed) + "_";
    if (!first_good) {
      PrintFigure(key + "frames", -1, "(never good enough)");
      continue;
    }
    ++good;
    const PrecisionSample& sample = first_good->history.back();
    PrintFigure(key + "frames", static_cast<double>(sample.frames), "frames");
    PrintFigure(key + "time", sample.time_s, "s");
    least.resize(first_good->coverage.size());
    for (size_t m = 0; m < first_good->coverage.size(); ++m) {
      const MotionCoverageItem& item = first_good->coverage[m];
      PrintFigure(key + item.name, item.measured, item.unit);
      least[m].push_back(item.measured);
    }
    PrintFigure(key + "precision", *first_good->precision_mm, "mm");
    PrintFigure(key + "condition", first_good->scaled_condition, "");
  }
  PrintFigure("seeds_good_enough", good, "");
  const std::vector<MotionCoverageItem> names = CompareCoverage({}, {});
  for (size_t m = 0; m < least.size(); ++m) {
    PrintFigure("least_" + names[m].name, *std::min_element(least[m].begin(), least[m].end()),
                names[m].unit);
  }
  return kExitOk;
}

}  // namespace

void AddBenchCoverage(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchCoverageArguments>();
  CLI::App* cmd = bench.add_subcommand(
      "coverage", "the motion simulated scans hold when they first become good enough");
  cmd->add_option("--phantom", args->phantom, "single-wall or cambridge")->capture_default_str();
  cmd->add_option("--seeds", args->seeds, "seeds 1..N")->capture_default_str();
  cmd->add_option("--frames", args->frames, "frames per scan")->capture_default_str();
  cmd->add_option("--frame-rate", args->frame_rate, "frames per second")->capture_default_str();
  cmd->add_option("--step", args->step, "frames between solves")->capture_default_str();
  cmd->add_option("--target-mm", args->target_mm, "good enough below this corner precision")
      ->capture_default_str();
  cmd->add_option("--max-condition", args->max_condition, "... and this condition number")
      ->capture_default_str();
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunBenchCoverage(*args); });
  });
}

}  // namespace uscal::cli
