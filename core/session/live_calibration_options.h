#pragma once
// What a live calibration is asked to do (issue 20): the phantom and how its frames are
// segmented, how often to solve, the precision that is "good enough", and where the
// observations are kept as they arrive (crash-safe).
#include <string>

#include "core/calibration/calibration_options.h"
#include "core/data/phantom.h"
#include "core/segmentation/line_detector_options.h"
#include "core/session/live_coverage.h"

namespace uscal {

struct LiveCalibrationOptions {
  // The plane phantoms (single wall, Cambridge) are segmented by Prager's line detector.
  Phantom phantom = Phantom::kCambridge;
  // The detector; an empty ROI means the middle 80 % of the first frame (10 % margins, as
  // docs/line-detection.md uses on the simulator's images).
  LineDetectorOptions detector;
  // A solve starts when this many frames with features arrived since the last one, or this
  // many seconds of frames passed (whichever first), and no solve is running.
  int solve_every_frames = 15;
  double solve_every_s = 1.0;
  // "Good enough": predicted corner precision below target_mm and the scaled condition
  // number below max_condition (Schroeer's rule of thumb quoted in Prager 1998).
  double target_mm = 0.5;
  double max_condition = 100;
  // What a well-posed scan of this phantom needs (docs/live-calibration.md, the sweep);
  // CoverageNeedsFor(phantom) when not set by the caller.
  CoverageNeeds needs = CoverageNeedsFor(Phantom::kCambridge);
  // The engine's settings (the method is the phantom's; the image size is the frames').
  CalibrationOptions calibration;
  // The observations as a lines CSV (docs/formats.md 2.2), one row appended and flushed per
  // frame, so a crash keeps every frame segmented before it; "": not kept on disk.
  std::string observations_path;

  bool IsValid(std::string* why) const;
};

}  // namespace uscal
