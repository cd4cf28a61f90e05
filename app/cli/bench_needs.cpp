// uscal bench needs: the sweep that chose the live calibration's needs (docs/live-
// calibration.md, "Thresholds"; core/session/live_needs_sweep.h). For each motion, the
// paper protocol's range of it is narrowed step by step while the others keep theirs; each
// range is scanned with every seed and fed to the live calibration frame by frame. The
// need is what the motion held at the first good enough solve on the narrowest range that
// still left the quorum of seeds good enough.
#include <memory>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/session/live_needs_sweep.h"
#include "core/simulation/advice_following_operator.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct BenchNeedsArguments {
  std::string phantom = "cambridge";
  NeedsSweepOptions sweep;
  std::vector<std::string> motions = {"tilt", "rock", "twist", "depth"};
};

int RunBenchNeeds(BenchNeedsArguments args) {
  const std::optional<Phantom> phantom = ParsePhantom(args.phantom);
  if (!phantom) throw InputError("--phantom: '" + args.phantom + "' is not one of single-wall, cambridge");
  args.sweep.phantom = *phantom;
  args.sweep.motions.clear();
  for (const std::string& name : args.motions) {
    const std::optional<ProbeMotion> motion = ParseProbeMotion(name);
    if (!motion) throw InputError("--motions: '" + name + "' is not one of tilt, rock, twist, depth");
    args.sweep.motions.push_back(*motion);
  }
  std::string why;
  if (!args.sweep.IsValid(&why)) throw InputError("uscal bench needs: " + why);
  const NeedsSweepReport report = SweepNeeds(args.sweep, [](const NeedsSweepRow& row) {
    const std::string key = std::string(ProbeMotionName(row.motion)) + "_" +
                            std::to_string(static_cast<int>(std::lround(100 * row.fraction))) +
                            "pct_";
    PrintFigure(key + "range", row.range, row.motion == ProbeMotion::kDepth ? "%" : "deg");
    PrintFigure(key + "good_enough", row.good, "of " + std::to_string(row.seeds) + " seeds");
    if (row.least_held) {
      PrintFigure(key + "least_held", *row.least_held,
                  row.motion == ProbeMotion::kDepth ? "%" : "deg");
    }
  });
  std::printf("%s", report.FullReport().c_str());
  return kExitOk;
}

}  // namespace

void AddBenchNeeds(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchNeedsArguments>();
  NeedsSweepOptions& s = args->sweep;
  CLI::App* cmd = bench.add_subcommand(
      "needs", "the least range of each motion with which most simulated scans become good enough");
  cmd->add_option("--phantom", args->phantom, "single-wall or cambridge")->capture_default_str();
  cmd->add_option("--seeds", s.seeds, "seeds 1..N")->capture_default_str();
  cmd->add_option("--quorum", s.quorum, "seeds that must become good enough")->capture_default_str();
  cmd->add_option("--frames", s.frames, "frames per scan")->capture_default_str();
  cmd->add_option("--frame-rate", s.frame_rate_hz, "frames per second")->capture_default_str();
  cmd->add_option("--width", s.width, "image width")->capture_default_str();
  cmd->add_option("--height", s.height, "image height")->capture_default_str();
  cmd->add_option("--step", s.solve_every_frames, "frames between solves")->capture_default_str();
  cmd->add_option("--target-mm", s.target_mm, "good enough below this corner precision")
      ->capture_default_str();
  cmd->add_option("--max-condition", s.max_condition, "... and this condition number")
      ->capture_default_str();
  cmd->add_option("--fractions", s.fractions, "ranges tried, fractions of the protocol's, falling")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--motions", args->motions, "motions narrowed: tilt,rock,twist,depth")
      ->delimiter(',')
      ->capture_default_str();
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunBenchNeeds(*args); });
  });
}

}  // namespace uscal::cli
