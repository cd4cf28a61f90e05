#include "core/evaluation/n_wire_model_selection.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <set>

#include "core/evaluation/n_wire_validation.h"
#include "core/util/errors.h"

namespace uscal {

bool NWireSelectionOptions::IsValid(std::string* why) const {
  if (folds < 2) return *why = "folds must be >= 2", false;
  return true;
}

std::vector<NWireCalibrationOptions> DefaultNWireCandidates(const NWireCalibrationOptions& base) {
  std::vector<NWireCalibrationOptions> candidates;
  // The middle-wire cost has no phantom pose to estimate.
  std::vector<NWireCost> costs{NWireCost::kPointToWire};
  if (!base.estimate_pose) costs.push_back(NWireCost::kMiddleWirePoint);
  for (NWireCost cost : costs) {
    NWireCalibrationOptions plain = base;
    plain.cost = cost;
    plain.reject_frames = false;
    plain.calibration.use_ransac = false;
    NWireCalibrationOptions robust = plain;
    robust.calibration.use_ransac = true;
    robust.calibration.ransac.max_error =
        DefaultRansacThreshold(cost == NWireCost::kPointToWire ? CalibrationMethod::kWirePhantom
                                                               : CalibrationMethod::kPointer);
    NWireCalibrationOptions rejecting = plain;
    rejecting.reject_frames = true;
    candidates.insert(candidates.end(), {plain, robust, rejecting});
  }
  return candidates;
}

NWireSelection SelectNWireCalibration(const TrackedPoints& dots, const PhantomDefinition& phantom,
                                      const std::vector<NWireCalibrationOptions>& candidates,
                                      const NWireSelectionOptions& options,
                                      const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("N-wire selection options: " + why);
  std::set<int> frame_set;
  for (const TrackedPoint& dot : dots) frame_set.insert(dot.frame);
  const std::vector<int> frames(frame_set.begin(), frame_set.end());
  if (frames.size() < static_cast<size_t>(2 * options.folds)) {
    throw UnidentifiableError(
        std::to_string(frames.size()) + " frames are too few to choose the calibration by " +
        std::to_string(options.folds) + "-fold cross-validation; record more frames");
  }
  // Block k holds frames [k n / folds, (k + 1) n / folds) of the sorted frame list.
  std::vector<int> block_of_frame_index(frames.size());
  for (size_t i = 0; i < frames.size(); ++i)
    block_of_frame_index[i] = static_cast<int>(i * options.folds / frames.size());
  std::vector<int> block_of_dot(dots.size());
  for (size_t i = 0; i < dots.size(); ++i) {
    const size_t at =
        std::lower_bound(frames.begin(), frames.end(), dots[i].frame) - frames.begin();
    block_of_dot[i] = block_of_frame_index[at];
  }

  NWireSelection selection;
  double best = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < candidates.size(); ++c) {
    NWireCandidateScore score;
    score.options = candidates[c];
    for (int fold = 0; fold < options.folds && score.failure.empty(); ++fold) {
      if (Cancelled(control)) return selection;
      ReportProgress(control, "cross-validating " + score.options.Name(),
                     static_cast<int64_t>(c * options.folds + fold),
                     static_cast<int64_t>(candidates.size() * options.folds));
      TrackedPoints train, held_out;
      for (size_t i = 0; i < dots.size(); ++i)
        (block_of_dot[i] == fold ? held_out : train).push_back(dots[i]);
      try {
        const NWireCalibrationResult fit = CalibrateNWirePhantom(train, phantom, score.options);
        score.fold_mean_mm.push_back(
            ValidateNWire(held_out, phantom, fit.report.probe_from_image.Matrix4()).mean_mm());
      } catch (const UnidentifiableError& e) {
        score.failure = "block " + std::to_string(fold + 1) + ": " + e.what();
      } catch (const InputError& e) {
        score.failure = "block " + std::to_string(fold + 1) + ": " + e.what();
      }
    }
    if (score.failure.empty()) {
      double sum = 0;
      for (double m : score.fold_mean_mm) sum += m;
      score.mean_mm = sum / static_cast<double>(score.fold_mean_mm.size());
      if (score.mean_mm < best) best = score.mean_mm, selection.chosen = static_cast<int>(c);
    }
    selection.candidates.push_back(score);
  }
  if (selection.chosen < 0) {
    throw UnidentifiableError(
        "no calibration method could be cross-validated on the calibration recording: " +
        (selection.candidates.empty() ? std::string("no candidates")
                                      : selection.candidates[0].failure));
  }
  return selection;
}

std::string NWireSelection::FullReport() const {
  std::string text =
      "method chosen by cross-validation on the calibration recording "
      "(PLUS's measure on held-out blocks of frames, mean over blocks):\n";
  char buffer[256];
  for (size_t c = 0; c < candidates.size(); ++c) {
    const NWireCandidateScore& s = candidates[c];
    if (!s.failure.empty()) {
      text += "    " + s.options.Name() + ": failed, " + s.failure + "\n";
      continue;
    }
    std::snprintf(buffer, sizeof(buffer),
                  "  %s %-32s %.4f mm  (blocks:", static_cast<int>(c) == chosen ? "*" : " ",
                  s.options.Name().c_str(), s.mean_mm);
    text += buffer;
    for (double m : s.fold_mean_mm) {
      std::snprintf(buffer, sizeof(buffer), " %.3f", m);
      text += buffer;
    }
    text += ")\n";
  }
  return text;
}

}  // namespace uscal
