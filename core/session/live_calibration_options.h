#pragma once
// What a live calibration is asked to do (issue 20): the phantom and how its frames are
// segmented, how often to solve, the precision that is "good enough", and where the
// observations are kept as they arrive (crash-safe).
#include <optional>
#include <string>

#include "core/calibration/calibration_options.h"
#include "core/data/phantom.h"
#include "core/segmentation/line_detector_options.h"
#include "core/segmentation/point_target_detector.h"
#include "core/segmentation/wire_phantom_setup.h"
#include "core/session/live_coverage.h"

namespace uscal {

// How a phantom's frames become observations: a line per frame (single wall, Cambridge),
// labelled dots per frame (wire phantoms with N patterns), or a suggested point the user
// confirms (cross-wire).
enum class LiveFeatures { kLines, kWireDots, kSuggestions };
// nullopt for the phantoms the live calibration does not take (pointer, pivot).
std::optional<LiveFeatures> LiveFeaturesOf(Phantom phantom);
// "lines", "dots", "confirmed": the status's word for frames with features.
const char* LiveFeaturesWord(LiveFeatures features);

// What a well-posed live scan of `phantom` needs: the plane phantoms' from their sweep
// (CoverageNeedsFor); the wire phantoms' and the cross-wire's from theirs
// (docs/live-calibration.md, "Wire phantoms").
CoverageNeeds LiveCoverageNeedsFor(Phantom phantom);

struct LiveCalibrationOptions {
  Phantom phantom = Phantom::kCambridge;
  // The plane phantoms' line detector; its ROI (an empty one: the session's default, the
  // middle 80 % of the first frame) bounds the cross-wire's suggestions too.
  LineDetectorOptions detector;
  // Wire phantoms: the definition with its N patterns, PLUS's segmentation parameters and,
  // when known, Phantom->Reference (LoadWirePhantomSetup: a definition or a PLUS config).
  std::optional<WirePhantomSetup> wire_setup;
  // The cross-wire's suggestions (its shape is set to the cross's).
  PointTargetDetectorOptions point_detector;
  // A solve starts when this many frames with features arrived since the last one, or this
  // many seconds of frames passed (whichever first), and no solve is running.
  int solve_every_frames = 15;
  double solve_every_s = 1.0;
  // "Good enough": predicted corner precision below target_mm and the scaled condition
  // number below max_condition (Schroeer's rule of thumb quoted in Prager 1998).
  double target_mm = 0.5;
  double max_condition = 100;
  // What a well-posed scan of this phantom needs (docs/live-calibration.md, the sweep);
  // LiveCoverageNeedsFor(phantom) when not set by the caller.
  CoverageNeeds needs = CoverageNeedsFor(Phantom::kCambridge);
  // The engine's settings (the method is the phantom's; the image size is the frames').
  CalibrationOptions calibration;
  // The observations, appended and flushed per frame (per confirmation for the cross-wire),
  // so a crash keeps every one taken before it: a lines CSV (docs/formats.md 2.2) for the
  // plane phantoms, a points CSV (2.1) otherwise; "": not kept on disk.
  std::string observations_path;

  // The settings for `phantom`: its needs, and for the cross-wire robust solves (RANSAC at
  // calibrate's threshold): a confirmed suggestion can still be off the cross (a frame that
  // misses the crossing looks the same), all the more when every one is confirmed.
  static LiveCalibrationOptions For(Phantom phantom);
  LiveFeatures features() const;  // LiveFeaturesOf(phantom); valid options only
  bool IsValid(std::string* why) const;
};

}  // namespace uscal
