#pragma once
// How well point-target proposals (PointTargetDetector) match the true targets of a scan
// (issue "line detection", Must show): the hit rate and the pixel error, to compare with a
// user's click (Prager 1998 located crosses by hand to about a pixel or two; Table 3's
// residuals of 1-2 mm include that).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/segmentation/point_target_detector.h"

namespace uscal {

struct PointTargetScoringOptions {
  // A true target is hit when a proposal lies within this distance, pixels (about the
  // size of a dot at the default 0.083 mm/pixel: 0.5 mm).
  double hit_radius_px = 6.0;
  // Only proposals at least this confident count (0.5 is PointTargetDetector's threshold).
  double min_confidence = 0.5;

  bool IsValid(std::string* why) const;
};

struct PointTargetScore {
  int frames = 0;           // frames scored
  int targets = 0;          // true targets over all frames
  int hits = 0;             // targets with a proposal within hit_radius_px
  int proposals = 0;        // confident proposals over all frames
  int false_proposals = 0;  // confident proposals farther than hit_radius_px from every target
  int frames_with_proposal = 0;
  std::vector<double> errors_px;  // one per hit: distance to the nearest proposal, ascending
  Eigen::Vector2d offset_sum_px = Eigen::Vector2d::Zero();  // sum over hits of proposal - target

  // Mean signed (du, dv) of the hits: a systematic offset shows here (v: + = deeper).
  Eigen::Vector2d MeanOffset() const;

  double HitRate() const;
  // Quantile q in [0, 1] of errors_px (nearest rank); 0 when there is no hit.
  double ErrorQuantile(double q) const;
  // "frames 159, targets 151, hits 142 (94.0 %), error median 2.10 px, p95 4.94 px, mean
  // offset (0.10, 1.90) px, false 202 of 344 proposals"
  std::string BriefReport() const;
};

// Scores one frame's proposals against its true target positions and adds to `score`.
void ScorePointTargetFrame(const std::vector<PointTargetCandidate>& proposals,
                           const std::vector<Eigen::Vector2d>& targets,
                           const PointTargetScoringOptions& options, PointTargetScore* score);

}  // namespace uscal
