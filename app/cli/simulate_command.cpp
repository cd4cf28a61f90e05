// uscal simulate: a simulated tracked freehand examination of a calibration phantom
// (cli.md; core/simulation). Writes S.igs.mha and S.truth.json (formats.md 2.4), and on
// request a contact sheet PNG of a dozen frames. `--phantom stylus-landmarks --plus-config CFG`
// simulates a phantom registration instead: a poses-only recording of a stylus touching the
// device set's landmarks (core/simulation/stylus_landmarks.h).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/phantom_definition_flag.h"
#include "app/cli/progress_line.h"
#include "app/cli/standard_output.h"
#include "core/io/phantom_json.h"
#include "core/io/plus_config.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/contact_sheet.h"
#include "core/simulation/simulator.h"
#include "core/simulation/stylus_landmarks.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct SimulateArguments {
  SimulationOptions options;
  std::string phantom;
  std::string protocol = "paper";
  std::string probe = "linear";
  std::string phantom_def;
  std::string out;
  std::string contact_sheet;
  std::string plus_config;
};

constexpr const char* kStylusLandmarks = "stylus-landmarks";

int RunSimulateStylusLandmarks(const SimulateArguments& args) {
  if (args.plus_config.empty())
    throw InputError("--phantom stylus-landmarks needs --plus-config CFG.xml (its <Landmarks>)");
  if (args.out.empty()) throw InputError("--out: give the sequence to write (S.igs.mha)");
  const PlusConfiguration config = ReadPlusConfiguration(args.plus_config);
  if (!config.phantom || config.phantom->landmarks.empty()) {
    throw InputError(args.plus_config + ": <PhantomDefinition> has no <Landmarks>");
  }
  StylusLandmarkOptions options = DefaultStylusLandmarkPlacement(args.options.seed);
  options.noise_position_mm = args.options.noise_position_mm;
  options.noise_rotation_deg = args.options.noise_rotation_deg;
  const StylusLandmarkScan scan = SimulateStylusOnLandmarks(config.phantom->landmarks, options);
  nlohmann::json truth;
  truth["scenario"] = kStylusLandmarks;
  // The settings too, so that another run (another seed, other noise) has another scan id.
  truth["seed"] = args.options.seed;
  truth["noise"] = {{"noise_position_mm", options.noise_position_mm},
                    {"noise_rotation_deg", options.noise_rotation_deg}};
  truth["tip_in_tool"] = {scan.tip_in_stylus.x(), scan.tip_in_stylus.y(), scan.tip_in_stylus.z()};
  std::vector<double> matrix;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) matrix.push_back(scan.true_reference_from_phantom(row, col));
  }
  truth["reference_from_phantom"] = matrix;
  const std::string truth_path = TruthPathForSequence(args.out);
  TrackedSequence sequence = scan.sequence;  // gains the pair's scan id
  WriteSequenceWithTruth(&sequence, truth, args.out);
  std::printf("stylus on %zu landmarks, seed %llu, noise %.3f mm / %.3f deg RMS\nwrote %s and %s\n",
              config.phantom->landmarks.size(), static_cast<unsigned long long>(args.options.seed),
              options.noise_position_mm, options.noise_rotation_deg, args.out.c_str(),
              truth_path.c_str());
  return kExitOk;
}

template <typename Enum>
Enum ParseFlag(const std::optional<Enum>& parsed, const std::string& flag, const std::string& text,
               const std::string& allowed) {
  if (!parsed) throw InputError(flag + ": '" + text + "' is not one of " + allowed);
  return *parsed;
}

bool EndsWith(const std::string& text, const std::string& ending) {
  return text.size() >= ending.size() &&
         text.compare(text.size() - ending.size(), ending.size(), ending) == 0;
}

void WritePng(const cv::Mat& image, const std::string& path) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError(path + ": cannot encode the PNG");
  WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

int RunSimulate(SimulateArguments args) {
  if (args.phantom == kStylusLandmarks) return RunSimulateStylusLandmarks(args);
  SimulationOptions& o = args.options;
  o.phantom = ParseFlag(ParsePhantom(args.phantom), "--phantom", args.phantom,
                        AllPhantomNames());
  o.protocol = ParseFlag(ParseScanProtocol(args.protocol), "--protocol", args.protocol,
                         AllProtocolNames());
  o.probe = ParseFlag(ParseProbeGeometry(args.probe), "--probe", args.probe, "linear|curvilinear");
  if (!args.phantom_def.empty()) {
    o.phantom_definition = ReadPhantomDefinition(PhantomDefinitionFile(args.phantom_def));
  }
  if (args.out.empty() && args.contact_sheet.empty()) {
    throw InputError("--out: give the sequence to write (S.igs.mha), or --contact-sheet");
  }
  RefuseStandardOutput("--out", args.out, "a sequence (binary pixels, and S.truth.json beside it)");
  RefuseStandardOutput("--contact-sheet", args.contact_sheet, "a PNG");
  if (!args.out.empty() && !EndsWith(args.out, ".mha") && !EndsWith(args.out, ".mhd") &&
      !EndsWith(args.out, ".nrrd")) {
    throw InputError("--out " + args.out +
                     ": expected a .igs.mha, .igs.mhd or .igs.nrrd file name");
  }
  if (!args.contact_sheet.empty() && o.phantom == Phantom::kPivot) {
    throw InputError("--contact-sheet: --phantom pivot records tracker data only, no images");
  }
  std::string why;
  if (!o.IsValid(&why)) throw InputError("simulate: " + why);

  ProgressLine progress("frames");
  const JobControl control(progress.Callback());
  SimulatedScan scan = Simulate(o, &control);
  progress.Finish();
  int visible = 0;
  for (const FeatureTruth& f : scan.truth.features) visible += f.points.empty() ? 0 : 1;
  const CalibrationParameters p = scan.truth.probe_from_image.Parameters();
  std::printf("phantom: %s, protocol: %s, seed: %llu\n", PhantomName(o.phantom),
              ProtocolName(o.protocol), static_cast<unsigned long long>(o.seed));
  std::printf("frames: %d (%d show the target), image: %d x %d, depth %.1f mm, %s probe\n",
              o.FrameCount(), visible, scan.sequence.width, scan.sequence.height, o.depth_mm,
              ProbeGeometryName(o.probe));
  if (!scan.truth.outlier_frames.empty() || !scan.truth.dropout_frames.empty()) {
    std::printf("outlier frames: %zu, dropout frames: %zu\n", scan.truth.outlier_frames.size(),
                scan.truth.dropout_frames.size());
  }
  if (o.phantom == Phantom::kPivot) {
    const Eigen::Vector3d& tip = scan.truth.tip_in_stylus;
    const Eigen::Vector3d& pivot = scan.truth.pivot_in_tracker;
    std::printf("true tip_in_stylus: %.3f %.3f %.3f mm, pivot_in_tracker: %.3f %.3f %.3f mm\n",
                tip.x(), tip.y(), tip.z(), pivot.x(), pivot.y(), pivot.z());
  } else {
    std::printf("true calibration: sx %.6f sy %.6f mm/pixel, x %.3f y %.3f z %.3f mm, "
                "alpha %.3f beta %.3f gamma %.3f deg\n",
                p.sx, p.sy, p.x, p.y, p.z, Degrees(p.angles.alpha), Degrees(p.angles.beta),
                Degrees(p.angles.gamma));
  }
  if (!args.out.empty()) {
    WriteSimulatedScan(&scan, args.out);
    std::printf("wrote %s and %s\n", args.out.c_str(), TruthPathForSequence(args.out).c_str());
  }
  if (!args.contact_sheet.empty()) {
    WritePng(MakeContactSheet(scan.sequence), args.contact_sheet);
    std::printf("wrote %s\n", args.contact_sheet.c_str());
  }
  return kExitOk;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "simulate a tracked freehand scan of a phantom: S.igs.mha + S.truth.json");
  SimulationOptions& o = args->options;
  cmd->add_option("--phantom", args->phantom, AllPhantomNames() + "|" + kStylusLandmarks)
      ->required();
  cmd->add_option("--frames", o.frames, "number of frames (default: Prager et al. 1998, Table 2)");
  cmd->add_option("--seed", o.seed, "random seed (same seed, same bytes)")->capture_default_str();
  cmd->add_option("--protocol", args->protocol, AllProtocolNames())->capture_default_str();
  cmd->add_option("--noise-pos", o.noise_position_mm, "tracker position noise, mm RMS")
      ->capture_default_str();
  cmd->add_option("--noise-rot", o.noise_rotation_deg, "tracker rotation noise, degrees RMS")
      ->capture_default_str();
  cmd->add_option("--outliers", o.outlier_fraction, "fraction of frames with gross pose errors")
      ->capture_default_str();
  cmd->add_option("--latency", o.latency_s, "video-tracker latency, s (pose read at t - latency)")
      ->capture_default_str();
  cmd->add_option("--dropouts", o.dropout_fraction, "fraction of frames with INVALID pose")
      ->capture_default_str();
  cmd->add_option("--frame-rate", o.frame_rate_hz, "frames per second")->capture_default_str();
  cmd->add_option("--phantom-def", args->phantom_def,
                  "wire phantom definition (formats.md 2.3), or a built-in one's name (n-wire)");
  cmd->add_option("--width", o.width, "image width, pixels")->capture_default_str();
  cmd->add_option("--height", o.height, "image height, pixels")->capture_default_str();
  cmd->add_option("--depth", o.depth_mm, "imaging depth, mm (sx = sy = depth / height)")
      ->capture_default_str();
  cmd->add_option("--probe", args->probe, "linear|curvilinear")->capture_default_str();
  cmd->add_option("--tilt-range", o.tilt_range_deg,
                  "peak-to-peak tilt about the image's lateral axis, degrees (default: the "
                  "protocol's)");
  cmd->add_option("--rock-range", o.rock_range_deg,
                  "peak-to-peak rocking within the scan plane, degrees (default: the protocol's)");
  cmd->add_option("--twist-range", o.twist_range_deg,
                  "peak-to-peak twist about the beam, degrees (default: the protocol's)");
  cmd->add_option("--max-inclination", o.max_inclination_deg,
                  "largest inclination of the beam to the vertical, degrees (default: the "
                  "protocol's; the single wall's is 19)");
  cmd->add_option("--beam-thickness", o.echo.beam_thickness_mm,
                  "elevational FWHM of the beam, mm")->capture_default_str();
  cmd->add_option("--specular-width", o.echo.specular_width_deg,
                  "a wall's echo falls as exp(-(incidence/width)^2), degrees; larger: a roughened "
                  "floor (Prager et al. 1998)")->capture_default_str();
  cmd->add_flag("--moving-phantom", o.moving_phantom, "the phantom carries a sensor");
  cmd->add_option("--out", args->out,
                  "sequence to write, S.igs.mha, .igs.mhd or .igs.nrrd (and S.truth.json)");
  cmd->add_option("--contact-sheet", args->contact_sheet, "also write a dozen frames as a PNG");
  cmd->add_option("--plus-config", args->plus_config,
                  "--phantom stylus-landmarks: the device set's <Landmarks>");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunSimulate(*args); });
  });
}

}  // namespace uscal::cli
