#include "core/session/live_coverage.h"

#include <algorithm>

namespace uscal {

CoverageNeeds CoverageNeedsFor(Phantom phantom) {
  // docs/live-calibration.md, "Thresholds": the ranges at which simulated scans of each
  // phantom (uscal bench coverage) reach a corner precision of 0.5 mm and a scaled condition
  // number below 100 in most seeds.
  CoverageNeeds needs;
  needs.tilt_deg = 20;
  needs.rock_deg = 20;
  needs.twist_deg = 20;
  needs.depth_fraction = 0.3;
  needs.lateral_fraction = 0.3;
  if (phantom == Phantom::kSingleWall) {
    needs.tilt_deg = 25;
    needs.rock_deg = 25;
  }
  return needs;
}

double MotionCoverageItem::fill() const {
  if (needed <= 0) return 1;
  return std::clamp(measured / needed, 0.0, 1.0);
}

std::vector<MotionCoverageItem> CompareCoverage(const MotionCoverage& c, const CoverageNeeds& n) {
  return {{LiveMotion::kTilt, "tilt", "deg", c.rotation_about_lateral_deg, n.tilt_deg},
          {LiveMotion::kRock, "rock", "deg", c.rotation_about_elevation_deg, n.rock_deg},
          {LiveMotion::kTwist, "twist", "deg", c.rotation_about_beam_deg, n.twist_deg},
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

}  // namespace uscal
