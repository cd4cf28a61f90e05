// uscal register-phantom: Phantom->Reference from a tracked stylus touching the phantom's
// landmarks (docs/plus-workflow.md; core/calibration/landmark_registration.h). The landmarks
// come from a PLUS device set, the tip from `uscal pivot`'s TIP.json or the device set's
// StylusTip->Stylus, the touches from a poses-only recording (one frame, or one range of
// frames averaged, per landmark). Prints FRE and the residuals, writes REG.json and, on
// request, a copy of the device set with the Phantom->Reference transform set.
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/calibration/landmark_registration.h"
#include "core/io/pivot_tip_json.h"
#include "core/io/plus_config.h"
#include "core/io/sequence_metafile.h"
#include "core/io/text_fields.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct RegisterPhantomArguments {
  std::string plus_config;
  std::string sequence;
  std::string tip;
  std::string stylus = "Stylus";
  std::string reference = "Reference";
  std::string frames;
  std::string out;
  std::string plus_config_out;
};

// "3,7,12-20": one item per landmark, a range's touches averaged (the tip held still).
std::vector<std::pair<int, int>> ParseFrameRanges(const std::string& text) {
  std::vector<std::pair<int, int>> ranges;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item(Trim(std::string_view(text).substr(start, comma - start)));
    const size_t dash = item.find('-', 1);
    const std::optional<long long> first = ParseInteger(item.substr(0, dash));
    const std::optional<long long> last =
        dash == std::string::npos ? first : ParseInteger(item.substr(dash + 1));
    if (!first || !last || *first < 0 || *last < *first) {
      throw InputError("--frames: '" + item + "' is not a frame index or a range a-b");
    }
    ranges.emplace_back(static_cast<int>(*first), static_cast<int>(*last));
    start = comma + 1;
  }
  return ranges;
}

// One touched point per landmark: every recorded tip, or the mean of each --frames range.
std::vector<Eigen::Vector3d> TouchedPoints(const RegisterPhantomArguments& args,
                                           const Eigen::Vector3d& tip, size_t landmark_count) {
  std::vector<int> frames;
  const std::vector<Eigen::Vector3d> tips =
      TipPositions(ReadSequenceMetafile(args.sequence), args.stylus, args.reference, tip,
                   args.sequence, &frames);
  if (args.frames.empty()) {
    if (tips.size() != landmark_count) {
      throw InputError(
          args.sequence + ": " + std::to_string(tips.size()) + " frames with stylus poses for " +
          std::to_string(landmark_count) +
          " landmarks: record one pose per landmark, or give --frames (one item per landmark)");
    }
    return tips;
  }
  std::vector<Eigen::Vector3d> touched;
  for (const auto& [first, last] : ParseFrameRanges(args.frames)) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (frames[i] >= first && frames[i] <= last) sum += tips[i], ++count;
    }
    if (count == 0) {
      throw InputError("--frames " + std::to_string(first) + "-" + std::to_string(last) +
                       ": no frame of " + args.sequence + " there has the stylus's pose");
    }
    touched.push_back(sum / count);
  }
  return touched;
}

int RunRegisterPhantom(const RegisterPhantomArguments& args) {
  const PlusConfiguration config = ReadPlusConfiguration(args.plus_config);
  if (!config.phantom || config.phantom->landmarks.empty()) {
    throw InputError(args.plus_config + ": <PhantomDefinition> has no <Landmarks>");
  }
  Eigen::Vector3d tip;
  if (!args.tip.empty()) {
    CheckSameScan(args.sequence, args.tip);  // the truth of `simulate --phantom stylus-landmarks`
    tip = ReadPivotTip(args.tip);
  } else if (const std::optional<Eigen::Matrix4d> stylus_from_tip = config.StylusFromTip()) {
    tip = stylus_from_tip->topRightCorner<3, 1>();
  } else {
    throw InputError(args.plus_config +
                     ": no StylusTip->Stylus transform: give --tip TIP.json (uscal pivot)");
  }
  const std::vector<PhantomLandmark>& landmarks = config.phantom->landmarks;
  const PhantomRegistrationReport report = RegisterPhantom(
      landmarks, TouchedPoints(args, tip, landmarks.size()), LandmarkRegistrationOptions{});
  std::fputs(report.FullReport().c_str(), stdout);

  std::vector<std::pair<std::string, std::string>> outputs{{args.out, report.ToJson()}};
  if (!args.plus_config_out.empty()) {
    PlusTransformElement transform;
    transform.from = "Phantom";
    transform.to = "Reference";
    transform.matrix = report.reference_from_phantom;
    transform.error_mm = report.fre_mm;
    outputs.emplace_back(args.plus_config_out,
                         PlusConfigurationFileWithTransform(args.plus_config, transform));
  }
  WriteFilesAtomically(outputs);
  return kExitOk;
}

}  // namespace

void AddRegisterPhantomCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RegisterPhantomArguments>();
  CLI::App* cmd = app.add_subcommand(
      "register-phantom",
      "Phantom->Reference from a tracked stylus touching the phantom's landmarks");
  cmd->add_option("--plus-config", args->plus_config,
                  "PLUS device set with the phantom's <Landmarks>")
      ->required();
  cmd->add_option("--sequence", args->sequence,
                  "poses-only recording (uscal record --poses-only, or PLUS): the stylus on each "
                  "landmark in turn")
      ->required();
  cmd->add_option("--tip", args->tip,
                  "TIP.json of uscal pivot (default: the device set's StylusTip->Stylus)");
  cmd->add_option("--stylus-tool", args->stylus, "the stylus's frame name in the recording")
      ->capture_default_str();
  cmd->add_option("--reference-tool", args->reference,
                  "the phantom's reference sensor in the recording (\"\": the tracker itself)")
      ->capture_default_str();
  cmd->add_option("--frames", args->frames,
                  "frames touching the landmarks, in the device set's order: \"0,1,2\" or ranges "
                  "averaged \"0-9,10-19\"");
  cmd->add_option("--out", args->out,
                  "REG.json to write (reference_from_phantom, fre_mm, landmarks)")
      ->required();
  cmd->add_option("--plus-config-out", args->plus_config_out,
                  "copy of the device set with Phantom->Reference set (Error = FRE)");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunRegisterPhantom(*args); });
  });
}

}  // namespace uscal::cli
