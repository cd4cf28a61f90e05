#include "core/session/live_coverage.h"

#include <algorithm>

namespace uscal {

CoverageNeeds CoverageNeedsFor(Phantom phantom) {
  // docs/live-calibration.md, "Thresholds" (`uscal bench needs`): one motion narrowed at a
  // time, the others at the paper protocol's range; the need is the least the motion held
  // at a first good enough solve on the ranges that still left most seeds good enough,
  // rounded down to 5. On the Cambridge phantom no single rotation is needed: the other two
  // determine the calibration (the joint rule, 20 degrees about two of the three axes, is
  // the engine's motion advice, identifiability.h). The single wall's sweep used its good
  // enough rule of 1.5 mm and a condition number below 400 (Prager 1998's "slightly
  // ill-conditioned"): both tilts are needed, the twist is not.
  CoverageNeeds needs;
  if (phantom == Phantom::kSingleWall) {
    needs.tilt_deg = 10;
    needs.rock_deg = 5;
    needs.twist_deg = 0;
    needs.depth_fraction = 0.30;
  } else {
    needs.tilt_deg = 0;
    needs.rock_deg = 0;
    needs.twist_deg = 0;
    needs.depth_fraction = 0.70;
  }
  // A line spans the ROI, the default ROI's 80 % of the width in every frame: 75 % keeps a
  // rounding of the line's ends from hiding it (not swept: no motion changes it).
  needs.lateral_fraction = 0.75;
  return needs;
}

double LateralNeedWithin(double roi_width_fraction, double need) {
  return std::clamp(roi_width_fraction - 0.05, 0.0, need);
}

double MotionCoverageItem::fill() const {
  if (needed <= 0) return 1;
  return std::clamp(measured / needed, 0.0, 1.0);
}

std::vector<MotionCoverageItem> CompareCoverage(const MotionCoverage& c, const CoverageNeeds& n) {
  // The sweep's needs are each rotation's least with the other two at the protocol's range;
  // together, calibrate's rule holds: while fewer than two axes turned kNeededRotationDeg,
  // every rotation short of it needs it (the advice then asks for it in the same words).
  const double joint = n.two_axes_rule && c.axes_turned < 2 ? kNeededRotationDeg : 0;
  return {{LiveMotion::kTilt, "tilt", "deg", c.rotation_about_lateral_deg,
           std::max(n.tilt_deg, joint)},
          {LiveMotion::kRock, "rock", "deg", c.rotation_about_elevation_deg,
           std::max(n.rock_deg, joint)},
          {LiveMotion::kTwist, "twist", "deg", c.rotation_about_beam_deg,
           std::max(n.twist_deg, joint)},
          {LiveMotion::kDepth, "depth", "%", 100 * c.depth_fraction, 100 * n.depth_fraction},
          {LiveMotion::kLateral, "lateral", "%", 100 * c.lateral_fraction,
           100 * n.lateral_fraction}};
}

const MotionCoverageItem* MostLacking(const std::vector<MotionCoverageItem>& items) {
  const MotionCoverageItem* lacking = nullptr;
  for (const MotionCoverageItem& item : items) {
    if (item.met()) continue;
    if (lacking == nullptr || item.fill() < lacking->fill()) lacking = &item;
  }
  return lacking;
}

std::vector<LiveMotion> MotionsNamedBy(const std::string& advice) {
  // The words of each motion in calibrate's advice (identifiability.cpp); a unit test
  // checks each MotionAdviceFor line and the "one axis only" line are read back.
  static const std::pair<LiveMotion, const char*> kWords[] = {
      {LiveMotion::kTilt, "tilt the probe"}, {LiveMotion::kRock, "rock"},
      {LiveMotion::kTwist, "twist"},         {LiveMotion::kDepth, "more depths"},
      {LiveMotion::kLateral, "sideways"}};
  std::vector<std::pair<size_t, LiveMotion>> found;
  for (const auto& [motion, words] : kWords) {
    const size_t at = advice.find(words);
    if (at != std::string::npos) found.emplace_back(at, motion);
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<LiveMotion> motions;
  for (const auto& entry : found) motions.push_back(entry.second);
  return motions;
}

}  // namespace uscal
