#include "core/segmentation/point_target_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uscal {

bool PointTargetScoringOptions::IsValid(std::string* why) const {
  if (!(hit_radius_px > 0)) return *why = "hit_radius_px must be > 0", false;
  if (!(min_confidence >= 0 && min_confidence < 1)) return *why = "min_confidence must be in [0, 1)", false;
  return true;
}

double PointTargetScore::HitRate() const { return targets > 0 ? static_cast<double>(hits) / targets : 0.0; }

Eigen::Vector2d PointTargetScore::MeanOffset() const {
  return hits > 0 ? Eigen::Vector2d(offset_sum_px / hits) : Eigen::Vector2d::Zero();
}

double PointTargetScore::ErrorQuantile(double q) const {
  if (errors_px.empty()) return 0;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * errors_px.size());
  return errors_px[static_cast<size_t>(std::max(1.0, rank)) - 1];
}

std::string PointTargetScore::BriefReport() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "frames %d, targets %d, hits %d (%.1f %%), error median %.2f px, p95 %.2f px, "
                "mean offset (%.2f, %.2f) px, false %d of %d proposals",
                frames, targets, hits, 100 * HitRate(), ErrorQuantile(0.5), ErrorQuantile(0.95),
                MeanOffset().x(), MeanOffset().y(), false_proposals, proposals);
  return text;
}

void ScorePointTargetFrame(const std::vector<PointTargetCandidate>& proposals,
                           const std::vector<Eigen::Vector2d>& targets,
                           const PointTargetScoringOptions& options, PointTargetScore* score) {
  std::vector<Eigen::Vector2d> confident;
  for (const PointTargetCandidate& c : proposals) {
    if (c.confidence >= options.min_confidence) confident.emplace_back(c.u, c.v);
  }
  ++score->frames;
  score->targets += static_cast<int>(targets.size());
  score->proposals += static_cast<int>(confident.size());
  score->frames_with_proposal += confident.empty() ? 0 : 1;
  // The proposal nearest to p, or nullptr when there is none.
  const auto nearest = [](const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& set) {
    const Eigen::Vector2d* best = nullptr;
    for (const Eigen::Vector2d& q : set) {
      if (best == nullptr || (p - q).norm() < (p - *best).norm()) best = &q;
    }
    return best;
  };
  for (const Eigen::Vector2d& target : targets) {
    const Eigen::Vector2d* proposal = nearest(target, confident);
    if (proposal == nullptr) continue;
    const double error = (*proposal - target).norm();
    if (error > options.hit_radius_px) continue;
    ++score->hits;
    score->offset_sum_px += *proposal - target;
    score->errors_px.insert(std::upper_bound(score->errors_px.begin(), score->errors_px.end(), error), error);
  }
  for (const Eigen::Vector2d& p : confident) {
    const Eigen::Vector2d* target = nearest(p, targets);
    score->false_proposals += target == nullptr || (p - *target).norm() > options.hit_radius_px ? 1 : 0;
  }
}

}  // namespace uscal
