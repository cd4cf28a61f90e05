// uscal temporal-calibrate SEQ: the video-tracker latency from a recording of a plane scanned
// while the probe moves up and down (devices/temporal_calibration.h). Prints the lag to set
// as the acquisition's video offset (`uscal record --video-offset`).
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/io/sequence_metafile.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "devices/temporal_calibration.h"

namespace uscal::cli {
namespace {

struct TemporalCalibrateArguments {
  std::string sequence;
  std::string roi;  // X,Y,W,H; empty: the whole image
  std::string curve;
  TemporalCalibrationOptions options;
};

RegionOfInterest ParseRectangleFlag(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw InputError("--roi: '" + item + "' is not a whole number (expected X,Y,W,H)");
    }
    values.push_back(value);
  }
  if (values.size() != 4) throw InputError("--roi: expected X,Y,W,H, got '" + text + "'");
  return RegionOfInterest::Rectangle(values[0], values[1], values[2], values[3]);
}

// lag_s,r2 per searched lag, for plotting the alignment curve.
void WriteCurve(const TemporalCalibrationReport& report, const std::string& path) {
  std::string text = "lag_s,r2\n";
  for (const auto& [lag, fit] : report.fit_by_lag) {
    char line[64];
    std::snprintf(line, sizeof(line), "%.4f,%.6f\n", lag, fit);
    text += line;
  }
  WriteFileAtomically(path, text);
}

int RunTemporalCalibrate(TemporalCalibrateArguments args) {
  if (!args.roi.empty()) args.options.line_detector.roi = ParseRectangleFlag(args.roi);
  // Streamed: one frame's pixels in memory at a time.
  SequenceMetafileReader reader(args.sequence);
  const SequenceFileInfo& info = reader.info();
  const TemporalCalibrationReport report = CalibrateVideoLatency(
      info.width, info.height, info.frames, [&](TrackedFrame* frame) { return reader.ReadNextFrame(frame); },
      args.options);
  std::fputs(report.FullReport().c_str(), stdout);
  if (!args.curve.empty()) {
    WriteCurve(report, args.curve);
    std::printf("wrote %s\n", args.curve.c_str());
  }
  return kExitOk;
}

}  // namespace

void AddTemporalCalibrateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<TemporalCalibrateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "temporal-calibrate",
      "video-tracker latency from a plane scanned while the probe moves up and down");
  TemporalCalibrationOptions& o = args->options;
  LineDetectorOptions& d = o.line_detector;
  cmd->add_option("SEQ", args->sequence, "the recording (.igs.mha/.igs.mhd)")->required();
  cmd->add_option("--roi", args->roi, "line detector ROI X,Y,W,H (default: the whole image)");
  cmd->add_option("--n", d.num_scan_lines, "scan lines")->capture_default_str();
  cmd->add_option("--sigma", d.sigma, "Gaussian width, pixels")->capture_default_str();
  cmd->add_option("--threshold", d.threshold, "edge threshold T")->capture_default_str();
  cmd->add_option("--distance", d.distance, "consensus distance d, pixels")->capture_default_str();
  cmd->add_option("--fraction", d.fraction, "acceptance fraction p")->capture_default_str();
  cmd->add_option("--max-lag", o.max_lag_s, "lags searched: -S..S seconds")->capture_default_str();
  cmd->add_option("--step", o.lag_step_s, "search grid, seconds")->capture_default_str();
  cmd->add_option("--min-lag-contrast", o.min_lag_contrast,
                  "1 - R^2 two frame periods from the best lag over that at it, needed (1: "
                  "accept a lag the motion barely determines)")
      ->capture_default_str();
  cmd->add_option("--probe", o.probe_transform, "the probe's transform")->capture_default_str();
  cmd->add_option("--curve", args->curve, "write lag_s,r2 of every searched lag to this CSV");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunTemporalCalibrate(*args); });
  });
}

}  // namespace uscal::cli
