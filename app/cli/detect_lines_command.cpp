// uscal detect-lines: Prager's automatic line detection (Prager et al. 1998, Appendix) over every
// frame of a tracked sequence (cli.md; core/segmentation). Streams the sequence frame by
// frame, writes the lines CSV (formats.md 2.2) atomically and, on request, one overlay PNG
// per frame; prints the accepted and rejected counts.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/progress_line.h"
#include "app/cli/roi_flags.h"
#include "app/cli/standard_output.h"
#include "core/io/lines_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/segmentation/line_detection_job.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct DetectLinesArguments {
  std::string sequence;
  RoiFlags roi;
  LineDetectionJobOptions job;
  std::string out;
};

int RunDetectLines(DetectLinesArguments args) {
  if (!args.roi.given()) throw InputError("--roi: give exactly one of --roi, --roi-polygon, --roi-sector");
  args.job.detector.roi = ParseRoi(args.roi);
  std::string why;
  if (!args.job.IsValid(&why)) throw InputError("uscal detect-lines: " + why);

  SequenceMetafileReader reader(args.sequence);
  const SequenceFileInfo& info = reader.info();
  if (info.width <= 0 || info.height <= 0) {
    ThrowInputError(args.sequence, 0, "has no images (a tracker-only sequence): nothing to detect");
  }
  if (!args.job.detector.roi.FitsInImage(info.width, info.height)) {
    throw InputError("--roi: " + args.job.detector.roi.description() + " extends beyond the " +
                     std::to_string(info.width) + " x " + std::to_string(info.height) + " images of " +
                     args.sequence);
  }
  if (!args.job.overlay_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(args.job.overlay_dir, error);
    if (error) ThrowInputError(args.job.overlay_dir, 0, "cannot create the folder: " + error.message());
  }

  LineDetectionJob job(
      args.job, info.width, info.height, [&reader](TrackedFrame* frame) { return reader.ReadNextFrame(frame); },
      info.frames);
  ProgressLine progress("frames");
  JobControl control(progress.Callback());
  const LineDetectionJobReport report = job.Run(&control);
  progress.Finish();
  WriteLinesCsv(report.ToLineRecords(), args.out);
  std::FILE* summary = SummaryStream(args.out);
  std::fprintf(summary, "%s\n", report.BriefReport().c_str());
  std::fprintf(summary, "roi: %s; n %d, sigma %g, T %g, d %g, p %g, max tilt %g deg\n",
               args.job.detector.roi.description().c_str(), args.job.detector.num_scan_lines,
               args.job.detector.sigma, args.job.detector.threshold, args.job.detector.distance,
               args.job.detector.fraction, args.job.detector.max_tilt_deg);
  std::fprintf(summary, "wrote %s\n", args.out.c_str());
  if (!args.job.overlay_dir.empty()) {
    std::fprintf(summary, "overlays: %s/frame_NNNN.png\n", args.job.overlay_dir.c_str());
  }
  return kExitOk;
}

}  // namespace

void AddDetectLinesCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<DetectLinesArguments>();
  LineDetectorOptions& d = args->job.detector;
  CLI::App* cmd = app.add_subcommand(
      "detect-lines",
      "find the line of a plane phantom in every frame (Prager et al. 1998, Appendix)");
  cmd->add_option("SEQ", args->sequence, "tracked sequence (.igs.mha / .igs.mhd / .igs.nrrd)")
      ->required();
  AddRoiFlags(cmd, &args->roi);
  cmd->add_option("--n", d.num_scan_lines, "n: vertical scan lines")->capture_default_str();
  cmd->add_option("--sigma", d.sigma, "sigma: Gaussian width, pixels")->capture_default_str();
  cmd->add_option("--threshold", d.threshold, "T: threshold on s', grey levels per pixel")
      ->capture_default_str();
  cmd->add_option("--distance", d.distance, "d: consensus distance, pixels")->capture_default_str();
  cmd->add_option("--fraction", d.fraction, "p: accept when consensus >= p * m")->capture_default_str();
  cmd->add_option("--max-tilt", d.max_tilt_deg,
                  "reject lines steeper than this, degrees (the lateral beam width biases them; 90: "
                  "keep all, as the paper)")
      ->capture_default_str();
  cmd->add_option("--threads", args->job.threads, "worker threads (0: all hardware threads)")
      ->capture_default_str();
  cmd->add_option("--overlay", args->job.overlay_dir, "write DIR/frame_NNNN.png overlays");
  cmd->add_option("--out", args->out, "lines CSV to write (formats.md 2.2); - for stdout")
      ->required();
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunDetectLines(*args); });
  });
}

}  // namespace uscal::cli
