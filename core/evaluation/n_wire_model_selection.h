#pragma once
// Choosing how to calibrate from an N-wire recording without looking at the validation
// recording: each candidate (cost, robust weights, frame rejection) is scored by k-fold
// cross-validation within the calibration recording. The frames are cut into k contiguous
// blocks (neighbouring frames of a freehand sweep are nearly the same view, so a random
// split would validate on frames the calibration as good as saw); each block in turn is
// held out, the rest calibrates, and PLUS's measure (n_wire_validation.h) is taken on the
// block. The candidate with the smallest mean over the blocks is chosen.
#include <string>
#include <vector>

#include "core/calibration/n_wire_calibration.h"
#include "core/util/job_control.h"

namespace uscal {

struct NWireSelectionOptions {
  int folds = 5;
  bool IsValid(std::string* why) const;
};

struct NWireCandidateScore {
  NWireCalibrationOptions options;
  std::vector<double> fold_mean_mm;  // PLUS's measure on each held-out block
  double mean_mm = 0;                // their mean
  std::string failure;               // why a fold could not be calibrated; empty if none
};

struct NWireSelection {
  std::vector<NWireCandidateScore> candidates;
  int chosen = -1;
  std::string FullReport() const;
};

// The candidates tried by default, from the user's base options: both costs (only
// point-to-wire when the phantom's pose is estimated), each plain, with RANSAC and with
// frame rejection.
std::vector<NWireCalibrationOptions> DefaultNWireCandidates(const NWireCalibrationOptions& base);

// Throws UnidentifiableError when no candidate calibrates every fold.
NWireSelection SelectNWireCalibration(const TrackedPoints& dots, const PhantomDefinition& phantom,
                                      const std::vector<NWireCalibrationOptions>& candidates,
                                      const NWireSelectionOptions& options,
                                      const JobControl* control = nullptr);

}  // namespace uscal
