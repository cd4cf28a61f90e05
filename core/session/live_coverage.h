#pragma once
// Coverage and guidance of a live calibration (issue 20): how much of each motion the
// identifiability analysis names (core/calibration/identifiability.h, Prager 1998 Fig. 4
// and 6) the observations hold, against what a well-posed scan of the phantom needs, and the
// one piece of advice that helps most now, in the words `uscal calibrate` uses.
#include <string>
#include <vector>

#include "core/calibration/identifiability.h"
#include "core/data/phantom.h"

namespace uscal {

// The motions, in the order the status lists them (the engine's, identifiability.h).
using LiveMotion = ProbeMotion;

// What a scan needs of each motion: rotation ranges in degrees, ranges of the features'
// image position as fractions of the image. The values come from a simulator sweep
// (docs/live-calibration.md, `uscal bench coverage`).
struct CoverageNeeds {
  double tilt_deg = 0;
  double rock_deg = 0;
  double twist_deg = 0;
  double depth_fraction = 0;
  double lateral_fraction = 0;
  // Calibrate's rule on top (20 degrees about two of the three axes, identifiability.h);
  // false when the method needs no rotation (an N-wire phantom whose pose is tracked).
  bool two_axes_rule = true;
};

CoverageNeeds CoverageNeedsFor(Phantom phantom);

// The lateral need within a ROI whose columns span `roi_width_fraction` of the image: a line
// cannot reach further than the ROI, so the need is the ROI's span less the 5 % that keeps a
// rounding of the line's ends from hiding it (CoverageNeedsFor's 75 % of the default 80 %),
// and never more than `need`.
double LateralNeedWithin(double roi_width_fraction, double need);

struct MotionCoverageItem {
  LiveMotion motion = LiveMotion::kTilt;
  std::string name;     // "tilt", "rock", "twist", "depth", "lateral"
  std::string unit;     // "deg" or "%"
  double measured = 0;  // degrees, or percent of the image
  double needed = 0;
  bool met() const { return measured >= needed; }
  // measured / needed, at most 1 (a coverage bar's fill).
  double fill() const;
};

// One item per motion, in LiveMotion order. With `needs.two_axes_rule`, while fewer than two
// rotation axes turned calibrate's 20 degrees (coverage.axes_turned), each rotation needs
// at least that.
std::vector<MotionCoverageItem> CompareCoverage(const MotionCoverage& coverage,
                                                const CoverageNeeds& needs);

// The motion whose coverage is furthest below its need; none when every need is met.
const MotionCoverageItem* MostLacking(const std::vector<MotionCoverageItem>& items);

// The motions a line of advice asks for, in the order it names them, read as the person at
// the probe reads it (the words of MotionAdviceFor and MotionAdvice: "tilt the probe",
// "rock", "twist", "more depths", "sideways"); none for advice that names no motion
// ("keep scanning", "good enough", a failure).
std::vector<LiveMotion> MotionsNamedBy(const std::string& advice);

}  // namespace uscal
