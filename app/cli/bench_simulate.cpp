// uscal bench simulate: how fast the simulator makes B-scans (issue 3: 500 frames of
// 640 x 480 in a few seconds on a two-core machine).
#include <chrono>
#include <ctime>
#include <memory>
#include <thread>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct Timing {
  double wall_s = 0;
  double cpu_s = 0;  // all threads: what the work costs whatever else the machine is doing
};

Timing TimeSimulation(const SimulationOptions& options) {
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  const SimulatedScan scan = Simulate(options);
  const auto stop = std::chrono::steady_clock::now();
  if (static_cast<int>(scan.sequence.frames.size()) != options.FrameCount()) {
    throw InputError("bench simulate: the simulation returned too few frames");
  }
  return {std::chrono::duration<double>(stop - start).count(),
          static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC};
}

}  // namespace

void AddBenchSimulate(CLI::App& bench, int* exit_code) {
  auto options = std::make_shared<SimulationOptions>();
  options->frames = 500;
  auto phantom = std::make_shared<std::string>("cambridge");
  CLI::App* cmd = bench.add_subcommand("simulate", "simulated B-scans per second");
  cmd->add_option("--phantom", *phantom, AllPhantomNames())->capture_default_str();
  cmd->add_option("--frames", options->frames, "frames to simulate")->capture_default_str();
  cmd->add_option("--width", options->width, "image width")->capture_default_str();
  cmd->add_option("--height", options->height, "image height")->capture_default_str();
  cmd->callback([options, phantom, exit_code] {
    *exit_code = RunReportingErrors([&] {
      const auto parsed = ParsePhantom(*phantom);
      if (!parsed) throw InputError("--phantom: '" + *phantom + "' is not one of " + AllPhantomNames());
      options->phantom = *parsed;
      std::string why;
      if (!options->IsValid(&why)) throw InputError("bench simulate: " + why);
      const int frames = options->FrameCount();
      const std::string size = std::to_string(options->width) + "x" + std::to_string(options->height);
      const Timing with_images = TimeSimulation(*options);
      const std::string key = "simulate_" + std::to_string(frames) + "_frames_" + size;
      PrintFigure("threads", std::thread::hardware_concurrency(), "");
      PrintFigure(key + "_s", with_images.wall_s, "s");
      PrintFigure(key + "_cpu_s", with_images.cpu_s, "s");
      PrintFigure("frames_per_s", frames / with_images.wall_s, "frames/s");
      SimulationOptions poses_only = *options;
      poses_only.render_images = false;
      PrintFigure("poses_only_frames_per_s", frames / TimeSimulation(poses_only).wall_s,
                  "frames/s");
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
