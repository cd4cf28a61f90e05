// uscal segment-wires: automatic, labelled wire-dot segmentation of an N-wire phantom
// recording (PLUS fCal's algorithm, core/segmentation/wire_segmenter.h). Streams the sequence
// frame by frame on all cores, writes the tracked points CSV (formats.md 2.1) with a wire
// label per dot and, where the phantom's pose is known (ReferenceToTracker x the config's
// Phantom->Reference), PhantomToTracker; on request one overlay PNG per frame.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/flag_numbers.h"
#include "app/cli/phantom_definition_flag.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/segmentation/wire_phantom_setup.h"
#include "core/segmentation/wire_segmentation_job.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct SegmentWiresArguments {
  std::string sequence;
  std::string config;
  std::string phantom_def;
  std::string out;
  std::string clip;
  double spacing = 0;
  std::string frames_report;
  WireSegmentationJobOptions job;
};

WirePhantomSetup LoadSetup(const SegmentWiresArguments& args) {
  if (args.config.empty() == args.phantom_def.empty()) {
    throw InputError(
        "uscal segment-wires: give exactly one of --config CFG.xml and --phantom-def DEF");
  }
  WirePhantomSetup setup = LoadWirePhantomSetup(
      args.config.empty() ? PhantomDefinitionFile(args.phantom_def) : args.config);
  if (args.spacing < 0 || !std::isfinite(args.spacing))
    throw InputError("--spacing: must be a positive number");
  if (args.spacing > 0) setup.parameters.approximate_spacing_mm_per_pixel = args.spacing;
  if (!args.clip.empty()) {
    const std::vector<int> n = ParseWholeNumbers(args.clip, 4, "--clip", "X,Y,W,H");
    if (n[0] < 0 || n[1] < 0 || n[2] < 1 || n[3] < 1) {
      throw InputError("--clip: X,Y must be >= 0 and W,H >= 1, got '" + args.clip + "'");
    }
    setup.parameters.clip_rectangle_origin = Eigen::Vector2i(n[0], n[1]);
    setup.parameters.clip_rectangle_size = Eigen::Vector2i(n[2], n[3]);
  }
  return setup;
}

int RunSegmentWires(const SegmentWiresArguments& args) {
  std::string why;
  if (!args.job.IsValid(&why)) throw InputError("uscal segment-wires: " + why);
  const WirePhantomSetup setup = LoadSetup(args);
  SequenceMetafileReader reader(args.sequence);
  const SequenceFileInfo& info = reader.info();
  const std::string problem =
      WireSegmentationProblem(setup.phantom, setup.parameters, info.width, info.height);
  if (!problem.empty()) ThrowInputError(args.sequence, 0, "cannot segment: " + problem);
  if (!args.job.overlay_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(args.job.overlay_dir, error);
    if (error)
      ThrowInputError(args.job.overlay_dir, 0, "cannot create the folder: " + error.message());
  }
  const WireSegmenter segmenter(setup.phantom, setup.parameters, info.width, info.height);
  WireSegmentationJob job(
      segmenter, args.job, [&reader](TrackedFrame* frame) { return reader.ReadNextFrame(frame); },
      info.frames);
  const WireSegmentationJobReport report = job.Run(nullptr);
  std::printf("%s\n", report.BriefReport().c_str());
  const TrackedPoints points = report.ToTrackedPoints(setup.reference_from_phantom);
  if (points.empty()) {
    throw UnidentifiableError(
        "no frame of " + args.sequence +
        " was segmented with a probe pose: check the phantom definition, the clip "
        "rectangle and the pixel spacing (see --overlay)");
  }
  WritePointsCsv(points, args.out);
  if (!args.frames_report.empty()) WriteFileAtomically(args.frames_report, report.FullReport());
  int with_phantom = 0;
  for (const TrackedPoint& point : points) with_phantom += point.tracker_from_phantom ? 1 : 0;
  std::printf("phantom '%s': %zu N patterns; spacing %g mm/pixel; search %d,%d %dx%d pixels\n",
              setup.phantom.name.c_str(), setup.phantom.patterns.size(),
              setup.parameters.approximate_spacing_mm_per_pixel, segmenter.setup().search.x,
              segmenter.setup().search.y, segmenter.setup().search.width,
              segmenter.setup().search.height);
  std::printf(
      "wrote %s: %zu labelled dots, %d with PhantomToTracker%s\n", args.out.c_str(), points.size(),
      with_phantom,
      setup.reference_from_phantom ? "" : " (no Phantom->Reference transform in the definition)");
  if (!args.job.overlay_dir.empty())
    std::printf("overlays: %s/frame_NNNN.png\n", args.job.overlay_dir.c_str());
  return kExitOk;
}

}  // namespace

void AddSegmentWiresCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SegmentWiresArguments>();
  CLI::App* cmd = app.add_subcommand(
      "segment-wires",
      "find and label the wire dots of an N-wire phantom in every frame (PLUS fCal's method)");
  cmd->add_option("SEQ", args->sequence, "tracked sequence (.igs.mha / .igs.mhd)")->required();
  cmd->add_option(
      "--config", args->config,
      "PLUS device-set configuration: phantom, <Segmentation> parameters, Phantom->Reference");
  cmd->add_option(
      "--phantom-def", args->phantom_def,
      "phantom definition with N patterns (JSON, formats.md 2.3, or a PLUS configuration), or "
      "a built-in one's name (n-wire)");
  cmd->add_option("--spacing", args->spacing,
                  "approximate pixel spacing, mm/pixel (overrides the config)");
  cmd->add_option("--clip", args->clip, "clip rectangle X,Y,W,H in pixels (overrides the config)");
  cmd->add_option("--threads", args->job.threads, "worker threads (0: all hardware threads)")
      ->capture_default_str();
  cmd->add_option("--overlay", args->job.overlay_dir, "write DIR/frame_NNNN.png overlays");
  cmd->add_option("--frames-report", args->frames_report,
                  "write each frame's status to this text file");
  cmd->add_option("--out", args->out, "tracked points CSV to write (formats.md 2.1)")->required();
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunSegmentWires(*args); });
  });
}

}  // namespace uscal::cli
