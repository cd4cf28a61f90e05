// uscal pivot: a tool's tip from poses about a fixed point (cli.md; Detmer et al. 1994, App.
// eq. 1-6; core/calibration/pivot_calibration.h). Poses come from a sequence's <Tool>ToTracker
// transforms or from a CSV with columns ToolToTracker_00 ... _23. Writes TIP.json.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/standard_output.h"
#include "core/calibration/pivot_calibration.h"
#include "core/io/poses_csv.h"
#include "core/io/tool_poses.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct PivotArguments {
  std::string sequence;
  std::string tool = "Stylus";
  std::string poses;
  std::string solver = "algebraic";
  bool ransac = false;
  double threshold = PivotOptions().ransac.max_error;
  uint64_t seed = 0;
  std::string out;
};

int RunPivot(const PivotArguments& args) {
  if (args.sequence.empty() == args.poses.empty()) throw InputError("give either --sequence SEQ or --poses POSES.csv");
  PivotOptions options;
  if (args.solver == "algebraic") {
    options.solver = PivotSolver::kAlgebraic;
  } else if (args.solver == "iterative") {
    options.solver = PivotSolver::kIterative;
  } else {
    throw InputError("--solver: '" + args.solver + "' is not one of algebraic, iterative");
  }
  options.use_ransac = args.ransac;
  options.ransac.max_error = args.threshold;
  options.ransac.seed = args.seed;
  const std::string source = args.poses.empty() ? args.sequence : args.poses;
  const std::vector<Eigen::Matrix4d> poses =
      args.poses.empty() ? ReadToolPoses(args.sequence, args.tool) : ReadPosesCsv(args.poses);
  const PivotReport report = CalibratePivot(poses, options, source);
  std::fputs(report.FullReport().c_str(), SummaryStream(args.out));
  WriteFileAtomically(args.out, report.ToJson());
  return kExitOk;
}

}  // namespace

void AddPivotCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PivotArguments>();
  CLI::App* cmd = app.add_subcommand("pivot", "pivot calibration: a tracked tool's tip from poses about a fixed point");
  cmd->add_option("--sequence", args->sequence, "tracked sequence with <Tool>ToTracker transforms");
  cmd->add_option("--tool", args->tool, "the tool's frame name in the sequence")->capture_default_str();
  cmd->add_option("--poses", args->poses, "CSV with columns ToolToTracker_00 ... ToolToTracker_23");
  cmd->add_option("--solver", args->solver, "algebraic|iterative (Detmer et al. 1994, eq. 5-6)")
      ->capture_default_str();
  cmd->add_flag("--ransac", args->ransac, "reject gross outliers with RANSAC first");
  cmd->add_option("--threshold", args->threshold, "RANSAC inlier threshold, mm")->capture_default_str();
  cmd->add_option("--seed", args->seed, "RANSAC seed")->capture_default_str();
  cmd->add_option("--out", args->out,
                  "TIP.json to write (tip_in_tool, pivot_in_tracker, rms_mm; - for stdout)")
      ->required();
  cmd->callback([args, exit_code] { *exit_code = RunReportingErrors([&] { return RunPivot(*args); }); });
}

}  // namespace uscal::cli
